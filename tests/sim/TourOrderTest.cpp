#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "TourOrder.hpp"

namespace
{
std::vector<std::vector<double>> distancesBetween(const std::vector<double> &x, const std::vector<double> &y)
{
    std::vector<std::vector<double>> cost(x.size(), std::vector<double>(x.size()));
    for (std::size_t i = 0; i < x.size(); ++i)
        for (std::size_t j = 0; j < x.size(); ++j)
            cost[i][j] = std::hypot(x[i] - x[j], y[i] - y[j]);
    return cost;
}

}  // namespace

TEST(TourOrder, GoesToTheNearSideFirstOnALine)
{
    // From 0 at x = 0: the points at -1 and -2 first, then 3 and 4 (1 + 1 + 5 + 1 = 8; the other way round is 10).
    const std::vector<double> x{0.0, 4.0, -2.0, 3.0, -1.0};
    const auto cost = distancesBetween(x, std::vector<double>(x.size(), 0.0));
    const std::vector<std::size_t> tour = nbv::shortOpenTour(cost);
    EXPECT_EQ(tour, (std::vector<std::size_t>{0, 4, 2, 3, 1}));
    EXPECT_DOUBLE_EQ(nbv::tourCost(cost, tour), 8.0);
}

TEST(TourOrder, IsNoWorseThanBruteForceByMuchOnSmallRandomSets)
{
    std::mt19937 random(7);
    std::uniform_real_distribution<double> coordinate(0.0, 10.0);
    for (int trial = 0; trial < 20; ++trial)
    {
        std::vector<double> x(7), y(7);
        for (std::size_t i = 0; i < x.size(); ++i)
            x[i] = coordinate(random), y[i] = coordinate(random);
        const auto cost = distancesBetween(x, y);
        const std::vector<std::size_t> tour = nbv::shortOpenTour(cost);
        ASSERT_EQ(tour.size(), x.size());
        EXPECT_EQ(tour.front(), 0u);
        std::vector<std::size_t> sorted = tour;
        std::sort(sorted.begin(), sorted.end());
        std::vector<std::size_t> order(x.size());
        std::iota(order.begin(), order.end(), 0);
        EXPECT_EQ(sorted, order);
        double best = nbv::tourCost(cost, order);
        while (std::next_permutation(order.begin() + 1, order.end()))
            best = std::min(best, nbv::tourCost(cost, order));
        // A local optimum of 2-opt and Or-opt: within a few percent of the best on such small sets.
        EXPECT_LE(nbv::tourCost(cost, tour), 1.1 * best) << "trial " << trial;
    }
}
