#pragma once

#include <vector>

namespace nbv
{
/// Exact squared Euclidean distance transform of a row-major grid (Felzenszwalb and Huttenlocher, 2012), in place:
/// cells holding 0 are the sources, cells holding +infinity the others; on return every cell holds the squared
/// distance, in cells, from its centre to the nearest source centre (+infinity when there is no source).
/// Linear in the number of cells. Ours because no Debian library offers an exact 2D transform on a plain float grid
/// without pulling in an image stack.
void squaredDistanceTransform(std::vector<float> &grid, int width, int height);

}  // namespace nbv
