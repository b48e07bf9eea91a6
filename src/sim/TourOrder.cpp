#include "TourOrder.hpp"

#include <algorithm>
#include <limits>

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

std::vector<std::size_t> nearestNeighbourTour(const std::vector<std::vector<double>> &cost)
{
    const std::size_t n = cost.size();
    std::vector<std::size_t> tour{0};
    std::vector<bool> visited(n, false);
    visited[0] = true;
    while (tour.size() < n)
    {
        std::size_t best = n;
        for (std::size_t node = 0; node < n; ++node)
            if (!visited[node] && (best == n || cost[tour.back()][node] < cost[tour.back()][best]))
                best = node;
        visited[best] = true;
        tour.push_back(best);
    }
    return tour;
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

}  // namespace

std::vector<std::size_t> shortOpenTour(const std::vector<std::vector<double>> &cost)
{
    if (cost.empty())
        return {};
    std::vector<std::size_t> tour = nearestNeighbourTour(cost);
    OpenTour open{cost, tour};
    bool improved = true;
    while (improved)
    {
        improved = improveByTwoOpt(open);
        improved = improveByOrOpt(open) || improved;
    }
    return tour;
}

double tourCost(const std::vector<std::vector<double>> &cost, const std::vector<std::size_t> &order)
{
    double total = 0.0;
    for (std::size_t k = 1; k < order.size(); ++k)
        total += cost[order[k - 1]][order[k]];
    return total;
}

}  // namespace nbv
