#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "nbv/exploration/TourOrder.hpp"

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

TEST(TourOrder, RestartsNeverLengthenTheTourAndRepeatWithTheirSeed)
{
    std::mt19937 random(11);
    std::uniform_real_distribution<double> coordinate(0.0, 10.0);
    for (int trial = 0; trial < 10; ++trial)
    {
        std::vector<double> x(25), y(25);
        for (std::size_t i = 0; i < x.size(); ++i)
            x[i] = coordinate(random), y[i] = coordinate(random);
        const auto cost = distancesBetween(x, y);
        const std::vector<std::size_t> restarted = nbv::shortOpenTour(cost, 30, 5);
        EXPECT_LE(nbv::tourCost(cost, restarted), nbv::tourCost(cost, nbv::shortOpenTour(cost)) + 1e-9);
        EXPECT_EQ(restarted, nbv::shortOpenTour(cost, 30, 5));
    }
}

TEST(LowLatencyTour, SeesTheHeavyNodeFirstWhereTheShortTourLeavesItForLast)
{
    // From 0 at x = 0: light nodes at -1 and -2, a heavy one at 3. The shortest tour goes left first (1 + 1 + 5);
    // the tour that sees most soonest takes the heavy node first (3 + 4 + 1).
    const std::vector<double> x{0.0, -1.0, -2.0, 3.0};
    const auto cost = distancesBetween(x, std::vector<double>(x.size(), 0.0));
    const std::vector<double> weight{0.0, 1.0, 1.0, 100.0};
    const std::vector<std::size_t> tour = nbv::lowLatencyTour(cost, weight, 0, 1);
    EXPECT_EQ(tour, (std::vector<std::size_t>{0, 3, 1, 2}));
    EXPECT_DOUBLE_EQ(nbv::weightedLatency(cost, weight, tour), 100.0 * 3.0 + 1.0 * 7.0 + 1.0 * 8.0);
    EXPECT_EQ(nbv::shortOpenTour(cost), (std::vector<std::size_t>{0, 1, 2, 3}));
}

TEST(LowLatencyTour, IsNearTheBestOrderOnSmallRandomSetsAndKeepsAGoodFirstOrder)
{
    std::mt19937 random(5);
    std::uniform_real_distribution<double> coordinate(0.0, 10.0), mass(0.1, 10.0);
    for (int trial = 0; trial < 20; ++trial)
    {
        std::vector<double> x(7), y(7), weight(7);
        for (std::size_t i = 0; i < x.size(); ++i)
            x[i] = coordinate(random), y[i] = coordinate(random), weight[i] = mass(random);
        const auto cost = distancesBetween(x, y);
        std::vector<std::size_t> order(x.size());
        std::iota(order.begin(), order.end(), 0);
        double best = nbv::weightedLatency(cost, weight, order);
        std::vector<std::size_t> best_order = order;
        while (std::next_permutation(order.begin() + 1, order.end()))
            if (nbv::weightedLatency(cost, weight, order) < best)
            {
                best = nbv::weightedLatency(cost, weight, order);
                best_order = order;
            }
        const std::vector<std::size_t> tour = nbv::lowLatencyTour(cost, weight, 10, 3);
        EXPECT_LE(nbv::weightedLatency(cost, weight, tour), 1.1 * best) << "trial " << trial;
        // Begun from the best order, local moves cannot improve on it.
        EXPECT_EQ(nbv::lowLatencyTour(cost, weight, 0, 3, best_order), best_order);
    }
}
