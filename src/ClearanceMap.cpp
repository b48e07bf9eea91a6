#include "nbv/ClearanceMap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nbv
{
namespace
{
/// One dimension of the squared Euclidean distance transform of Felzenszwalb and Huttenlocher (2012):
/// the lower envelope of parabolas rooted at each sample.
void distanceTransform1d(const std::vector<float> &f, std::vector<float> &d, std::vector<int> &v, std::vector<float> &z)
{
    constexpr float kInf = std::numeric_limits<float>::infinity();
    const int n = static_cast<int>(f.size());
    int k = -1;  // index of the rightmost parabola of the envelope
    for (int q = 0; q < n; ++q)
    {
        if (f[q] == kInf)
            continue;
        float s = -kInf;
        while (k >= 0)
        {
            const int p = v[k];
            s = ((f[q] + static_cast<float>(q * q)) - (f[p] + static_cast<float>(p * p))) / (2.f * (q - p));
            if (s > z[k])
                break;
            --k;
        }
        if (k < 0)
            s = -kInf;
        ++k;
        v[k] = q;
        z[k] = s;
        z[k + 1] = kInf;
    }
    if (k < 0)
    {
        std::fill(d.begin(), d.end(), kInf);
        return;
    }
    k = 0;
    for (int q = 0; q < n; ++q)
    {
        while (z[k + 1] < static_cast<float>(q))
            ++k;
        const int p = v[k];
        d[q] = static_cast<float>((q - p) * (q - p)) + f[p];
    }
}

}  // namespace

ClearanceMap::ClearanceMap(const OccupancyMap &map, double max_distance_m) : map_(map), max_distance_m_(max_distance_m)
{
    const double resolution = map.resolution();
    const int reach = static_cast<int>(std::ceil(max_distance_m / resolution));
    for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx)
        {
            const double distance = std::hypot(dx, dy) * resolution;
            if (distance < max_distance_m)
            {
                disk_offsets_.emplace_back(dx, dy);
                disk_distances_m_.push_back(static_cast<float>(distance));
            }
        }
    rebuild();
}

void ClearanceMap::update(const std::vector<Index> &changed_cells)
{
    for (const Index &cell : changed_cells)
    {
        if (map_.state(cell) == CellState::Occupied)
            stampObstacle(cell);
        else if (clearance(cell) == 0.0)
            stale_ = true;  // an obstacle went away
    }
}

void ClearanceMap::stampObstacle(const Index &cell)
{
    const GridGeometry &grid = map_.geometry();
    for (std::size_t i = 0; i < disk_offsets_.size(); ++i)
    {
        const Index neighbour = cell + disk_offsets_[i];
        if (!grid.contains(neighbour))
            continue;
        float &distance = distance_m_[grid.linear(neighbour)];
        distance = std::min(distance, disk_distances_m_[i]);
    }
}

void ClearanceMap::rebuildIfStale()
{
    if (stale_)
        rebuild();
}

void ClearanceMap::rebuild()
{
    const GridGeometry &grid = map_.geometry();
    const int width = grid.width();
    const int height = grid.height();
    constexpr float kInf = std::numeric_limits<float>::infinity();
    std::vector<float> squared(grid.cellCount(), kInf);
    for (std::size_t cell = 0; cell < grid.cellCount(); ++cell)
        if (map_.state(grid.indexOfLinear(cell)) == CellState::Occupied)
            squared[cell] = 0.f;

    const int longest = std::max(width, height);
    std::vector<float> f(longest), d(longest), z(longest + 1);
    std::vector<int> v(longest);
    f.resize(height);
    d.resize(height);
    for (int x = 0; x < width; ++x)
    {
        for (int y = 0; y < height; ++y)
            f[y] = squared[static_cast<std::size_t>(y) * width + x];
        distanceTransform1d(f, d, v, z);
        for (int y = 0; y < height; ++y)
            squared[static_cast<std::size_t>(y) * width + x] = d[y];
    }
    f.resize(width);
    d.resize(width);
    distance_m_.resize(grid.cellCount());
    const float resolution = static_cast<float>(grid.resolution());
    const float cap = static_cast<float>(max_distance_m_);
    for (int y = 0; y < height; ++y)
    {
        std::copy_n(squared.begin() + static_cast<std::ptrdiff_t>(y) * width, width, f.begin());
        distanceTransform1d(f, d, v, z);
        for (int x = 0; x < width; ++x)
            distance_m_[static_cast<std::size_t>(y) * width + x] = std::min(cap, std::sqrt(d[x]) * resolution);
    }
    stale_ = false;
}

}  // namespace nbv
