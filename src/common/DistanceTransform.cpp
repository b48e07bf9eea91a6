#include "nbv/common/DistanceTransform.hpp"

#include <algorithm>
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

void squaredDistanceTransform(std::vector<float> &grid, int width, int height)
{
    const int longest = std::max(width, height);
    std::vector<float> f(longest), d(longest), z(longest + 1);
    std::vector<int> v(longest);
    f.resize(height);
    d.resize(height);
    for (int x = 0; x < width; ++x)
    {
        for (int y = 0; y < height; ++y)
            f[y] = grid[static_cast<std::size_t>(y) * width + x];
        distanceTransform1d(f, d, v, z);
        for (int y = 0; y < height; ++y)
            grid[static_cast<std::size_t>(y) * width + x] = d[y];
    }
    f.resize(width);
    d.resize(width);
    for (int y = 0; y < height; ++y)
    {
        const auto row = grid.begin() + static_cast<std::ptrdiff_t>(y) * width;
        std::copy_n(row, width, f.begin());
        distanceTransform1d(f, d, v, z);
        std::copy_n(d.begin(), width, row);
    }
}

}  // namespace nbv
