#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "nbv/common/MinimumCostAssignment.hpp"

using nbv::minimumCostAssignment;
using Matrix = std::vector<std::vector<double>>;

namespace
{
constexpr double kForbidden = std::numeric_limits<double>::infinity();

/// The number of pairs and the cost of an assignment.
std::pair<int, double> pairsAndCost(const Matrix &cost, const std::vector<int> &assigned)
{
    int pairs = 0;
    double sum = 0.0;
    for (std::size_t row = 0; row < assigned.size(); ++row)
        if (assigned[row] >= 0)
        {
            ++pairs;
            sum += cost[row][static_cast<std::size_t>(assigned[row])];
        }
    return {pairs, sum};
}

/// The most pairs, then the least cost, over every injection of the smaller side into the larger.
std::pair<int, double> bestByBruteForce(const Matrix &cost)
{
    const std::size_t rows = cost.size(), columns = cost.front().size();
    std::vector<int> order(std::max(rows, columns));
    std::iota(order.begin(), order.end(), 0);
    std::pair<int, double> best{-1, 0.0};
    do
    {
        int pairs = 0;
        double sum = 0.0;
        for (std::size_t row = 0; row < rows; ++row)
        {
            const auto column = static_cast<std::size_t>(order[row]);
            if (column < columns && std::isfinite(cost[row][column]))
            {
                ++pairs;
                sum += cost[row][column];
            }
        }
        if (pairs > best.first || (pairs == best.first && sum < best.second))
            best = {pairs, sum};
    } while (std::next_permutation(order.begin(), order.end()));
    return best;
}
}  // namespace

TEST(MinimumCostAssignment, FindsTheCheapestPairingWhereGreedyChoiceFails)
{
    // Row 0 taking its cheapest column (0) forces row 1 onto 9: 1 + 9. The best is 2 + 2.
    const Matrix cost = {{1.0, 2.0}, {2.0, 9.0}};
    EXPECT_EQ(minimumCostAssignment(cost), (std::vector<int>{1, 0}));
}

TEST(MinimumCostAssignment, LeavesTheRowsOverWhenColumnsRunOut)
{
    const Matrix tall = {{5.0}, {1.0}, {3.0}};
    EXPECT_EQ(minimumCostAssignment(tall), (std::vector<int>{-1, 0, -1}));
    const Matrix wide = {{4.0, 1.0, 3.0}};
    EXPECT_EQ(minimumCostAssignment(wide), (std::vector<int>{1}));
    EXPECT_EQ(minimumCostAssignment({}), std::vector<int>{});
    EXPECT_EQ(minimumCostAssignment({{}, {}}), (std::vector<int>{-1, -1}));
}

TEST(MinimumCostAssignment, NeverPairsWhatIsForbiddenAndPairsAsManyAsItCan)
{
    // Row 1 can only take column 0; however dear, it gets it, and row 0 the other.
    const Matrix cost = {{1.0, 50.0}, {100.0, kForbidden}};
    EXPECT_EQ(minimumCostAssignment(cost), (std::vector<int>{1, 0}));
    const Matrix none = {{kForbidden, kForbidden}, {3.0, kForbidden}};
    EXPECT_EQ(minimumCostAssignment(none), (std::vector<int>{-1, 0}));
}

TEST(MinimumCostAssignment, AgreesWithBruteForceOnRandomMatrices)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> value(0.0, 10.0);
    std::uniform_int_distribution<int> size(1, 5);
    for (int trial = 0; trial < 300; ++trial)
    {
        Matrix cost(static_cast<std::size_t>(size(rng)), std::vector<double>(static_cast<std::size_t>(size(rng))));
        for (auto &row : cost)
            for (double &entry : row)
                entry = value(rng) < 1.5 ? kForbidden : std::round(value(rng));  // ties and forbidden pairs
        const std::vector<int> assigned = minimumCostAssignment(cost);
        std::vector<int> columns;
        for (const int column : assigned)
            if (column >= 0)
                columns.push_back(column);
        std::sort(columns.begin(), columns.end());
        ASSERT_EQ(std::adjacent_find(columns.begin(), columns.end()), columns.end()) << "a column given twice";
        const auto [pairs, sum] = pairsAndCost(cost, assigned);
        const auto [best_pairs, best_sum] = bestByBruteForce(cost);
        ASSERT_EQ(pairs, best_pairs) << "trial " << trial;
        ASSERT_NEAR(sum, best_sum, 1e-9) << "trial " << trial;
    }
}

TEST(MinimumCostAssignment, RefusesMatricesThatAreNotOne)
{
    EXPECT_THROW(minimumCostAssignment({{1.0, 2.0}, {1.0}}), std::invalid_argument);
    EXPECT_THROW(minimumCostAssignment({{std::nan("")}}), std::invalid_argument);
    EXPECT_THROW(minimumCostAssignment({{-1.0}}), std::invalid_argument);
}
