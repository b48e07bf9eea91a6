#include "nbv/exploration/TourOrder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace nbv
{
namespace
{
/// Moves count only when they gain more than rounding.
constexpr double kMinGain = 1e-9;

/// The cost between the nodes at positions a and b of `tour`; an open end (b == tour.size()) costs nothing.
struct OpenTour
{
    const std::vector<std::vector<double>> &cost;
    std::vector<std::size_t> &tour;

    double edge(std::size_t a, std::size_t b) const { return b >= tour.size() ? 0.0 : cost[tour[a]][tour[b]]; }
    double link(std::size_t node, std::size_t b) const { return b >= tour.size() ? 0.0 : cost[node][tour[b]]; }
};

/// The order that starts at node 0 and goes on, from the node it stands at, to the unvisited node that beats the
/// others by `better(from, a, b)` (the first of equals).
template <typename Better>
std::vector<std::size_t> greedyTour(std::size_t n, const Better &better)
{
    std::vector<std::size_t> tour{0};
    std::vector<bool> visited(n, false);
    visited[0] = true;
    while (tour.size() < n)
    {
        std::size_t best = n;
        for (std::size_t node = 1; node < n; ++node)
            if (!visited[node] && (best == n || better(tour.back(), node, best)))
                best = node;
        visited[best] = true;
        tour.push_back(best);
    }
    return tour;
}

std::vector<std::size_t> nearestNeighbourTour(const std::vector<std::vector<double>> &cost)
{
    return greedyTour(cost.size(),
                      [&](std::size_t from, std::size_t a, std::size_t b) { return cost[from][a] < cost[from][b]; });
}

/// Reverses tour[i..j] where that shortens the tour; true if some reversal did.
bool improveByTwoOpt(OpenTour &open)
{
    bool improved = false;
    std::vector<std::size_t> &tour = open.tour;
    for (std::size_t i = 1; i + 1 < tour.size(); ++i)
        for (std::size_t j = i + 1; j < tour.size(); ++j)
        {
            const double before = open.edge(i - 1, i) + open.edge(j, j + 1);
            const double after = open.cost[tour[i - 1]][tour[j]] + open.link(tour[i], j + 1);
            if (after < before - kMinGain)
            {
                std::reverse(tour.begin() + static_cast<std::ptrdiff_t>(i),
                             tour.begin() + static_cast<std::ptrdiff_t>(j) + 1);
                improved = true;
            }
        }
    return improved;
}

/// Moves the stretch tour[i .. i+length-1] between the nodes at p and p+1 (p outside the stretch and not just before
/// it), reversed or not, where that shortens the tour; true if it did.
bool tryOrMove(OpenTour &open, std::size_t i, std::size_t length)
{
    std::vector<std::size_t> &tour = open.tour;
    const std::size_t last = i + length - 1;
    const std::size_t first_node = tour[i], last_node = tour[last];
    const double removal_gain = open.edge(i - 1, i) + open.edge(last, last + 1) - open.link(tour[i - 1], last + 1);
    for (std::size_t p = 0; p < tour.size(); ++p)
    {
        if (p + 1 >= i && p <= last)
            continue;  // inside the stretch, or where it already is
        const double gap = open.edge(p, p + 1);
        const double forward = open.cost[tour[p]][first_node] + open.link(last_node, p + 1) - gap;
        const double backward = open.cost[tour[p]][last_node] + open.link(first_node, p + 1) - gap;
        if (std::min(forward, backward) >= removal_gain - kMinGain)
            continue;
        std::vector<std::size_t> stretch(tour.begin() + static_cast<std::ptrdiff_t>(i),
                                         tour.begin() + static_cast<std::ptrdiff_t>(last) + 1);
        if (backward < forward)
            std::reverse(stretch.begin(), stretch.end());
        std::vector<std::size_t> moved;
        for (std::size_t k = 0; k < tour.size(); ++k)
        {
            if (k < i || k > last)
                moved.push_back(tour[k]);
            if (k == p)
                moved.insert(moved.end(), stretch.begin(), stretch.end());
        }
        tour = moved;
        return true;
    }
    return false;
}

bool improveByOrOpt(OpenTour &open)
{
    bool improved = false;
    for (std::size_t length = 1; length <= 3; ++length)
        for (std::size_t i = 1; i + length <= open.tour.size(); ++i)
            improved = tryOrMove(open, i, length) || improved;
    return improved;
}

/// The double bridge of iterated local search (Martin, Otto and Felten 1991): with cuts a < b < c, A B C D becomes
/// A C B D, a change that 2-opt and Or-opt cannot undo in one move.
std::vector<std::size_t> doubleBridge(const std::vector<std::size_t> &tour, const std::size_t (&cuts)[3])
{
    const auto at = [&](std::size_t k) { return tour.begin() + static_cast<std::ptrdiff_t>(k); };
    std::vector<std::size_t> kicked(tour.begin(), at(cuts[0]));
    kicked.insert(kicked.end(), at(cuts[1]), at(cuts[2]));
    kicked.insert(kicked.end(), at(cuts[0]), at(cuts[1]));
    kicked.insert(kicked.end(), at(cuts[2]), tour.end());
    return kicked;
}

/// Improves `tour` by 2-opt and Or-opt moves until none shortens it.
void improveLocally(const std::vector<std::vector<double>> &cost, std::vector<std::size_t> &tour)
{
    OpenTour open{cost, tour};
    bool improved = true;
    while (improved)
    {
        improved = improveByTwoOpt(open);
        improved = improveByOrOpt(open) || improved;
    }
}

/// Iterated local search from a local optimum `best`: `restarts` times, a double bridge with cuts drawn from
/// `seed`'s generator, `improve` to the next local optimum, kept when `measure` says it is better.
template <typename Improve, typename Measure>
std::vector<std::size_t> iteratedLocalSearch(std::vector<std::size_t> best, unsigned int restarts, unsigned int seed,
                                             const Improve &improve, const Measure &measure)
{
    if (best.size() < 5)
        return best;  // a kick needs three cuts between nodes after the start
    double best_value = measure(best);
    std::mt19937 rng(seed);
    std::uniform_int_distribution<std::size_t> cut(1, best.size() - 1);
    for (unsigned int restart = 0; restart < restarts; ++restart)
    {
        std::size_t cuts[3] = {cut(rng), cut(rng), cut(rng)};
        std::sort(std::begin(cuts), std::end(cuts));
        if (cuts[0] == cuts[1] || cuts[1] == cuts[2])
            continue;
        std::vector<std::size_t> kicked = doubleBridge(best, cuts);
        improve(kicked);
        const double value = measure(kicked);
        if (value < best_value - kMinGain * (1.0 + std::abs(best_value)))
        {
            best = std::move(kicked);
            best_value = value;
        }
    }
    return best;
}

}  // namespace

std::vector<std::size_t> shortOpenTour(const std::vector<std::vector<double>> &cost)
{
    if (cost.empty())
        return {};
    std::vector<std::size_t> tour = nearestNeighbourTour(cost);
    improveLocally(cost, tour);
    return tour;
}

std::vector<std::size_t> shortOpenTour(const std::vector<std::vector<double>> &cost, unsigned int restarts,
                                       unsigned int seed)
{
    return iteratedLocalSearch(
        shortOpenTour(cost), restarts, seed, [&](std::vector<std::size_t> &tour) { improveLocally(cost, tour); },
        [&](const std::vector<std::size_t> &tour) { return tourCost(cost, tour); });
}

namespace
{
/// The order that starts at node 0 and goes on to the node of the best weight per cost from where it stands.
std::vector<std::size_t> bestRateTour(const std::vector<std::vector<double>> &cost, const std::vector<double> &weight)
{
    const auto rate = [&](std::size_t from, std::size_t to) { return weight[to] / std::max(cost[from][to], 1e-9); };
    return greedyTour(cost.size(),
                      [&](std::size_t from, std::size_t a, std::size_t b) { return rate(from, a) > rate(from, b); });
}

/// Moves of one node elsewhere and reversals of a stretch, the first that lowers the weighted latency taken, until
/// none does.
void lowerLatencyLocally(const std::vector<std::vector<double>> &cost, const std::vector<double> &weight,
                         std::vector<std::size_t> &tour)
{
    double current = weightedLatency(cost, weight, tour);
    bool improved = true;
    while (improved)
    {
        improved = false;
        for (std::size_t i = 1; i < tour.size() && !improved; ++i)
            for (std::size_t j = 1; j < tour.size() && !improved; ++j)
            {
                if (i == j)
                    continue;
                std::vector<std::size_t> moved = tour;
                const std::size_t node = moved[i];
                moved.erase(moved.begin() + static_cast<std::ptrdiff_t>(i));
                moved.insert(moved.begin() + static_cast<std::ptrdiff_t>(j), node);
                std::vector<std::size_t> reversed = tour;
                if (i < j)
                    std::reverse(reversed.begin() + static_cast<std::ptrdiff_t>(i),
                                 reversed.begin() + static_cast<std::ptrdiff_t>(j) + 1);
                for (std::vector<std::size_t> *candidate : {&moved, &reversed})
                {
                    const double latency = weightedLatency(cost, weight, *candidate);
                    if (latency < current - kMinGain * (1.0 + current))
                    {
                        tour = *candidate;
                        current = latency;
                        improved = true;
                        break;
                    }
                }
            }
    }
}

}  // namespace

double weightedLatency(const std::vector<std::vector<double>> &cost, const std::vector<double> &weight,
                       const std::vector<std::size_t> &order)
{
    double arrival = 0.0, total = 0.0;
    for (std::size_t k = 1; k < order.size(); ++k)
    {
        arrival += cost[order[k - 1]][order[k]];
        total += weight[order[k]] * arrival;
    }
    return total;
}

std::vector<std::size_t> lowLatencyTour(const std::vector<std::vector<double>> &cost, const std::vector<double> &weight,
                                        unsigned int restarts, unsigned int seed,
                                        const std::vector<std::size_t> &first_order)
{
    if (cost.empty())
        return {};
    std::vector<std::size_t> best = first_order.size() == cost.size() ? first_order : bestRateTour(cost, weight);
    lowerLatencyLocally(cost, weight, best);
    return iteratedLocalSearch(
        std::move(best), restarts, seed,
        [&](std::vector<std::size_t> &tour) { lowerLatencyLocally(cost, weight, tour); },
        [&](const std::vector<std::size_t> &tour) { return weightedLatency(cost, weight, tour); });
}

double tourCost(const std::vector<std::vector<double>> &cost, const std::vector<std::size_t> &order)
{
    double total = 0.0;
    for (std::size_t k = 1; k < order.size(); ++k)
        total += cost[order[k - 1]][order[k]];
    return total;
}

}  // namespace nbv
