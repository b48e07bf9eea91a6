#pragma once

#include <string>

namespace nbv
{
/// The bundled maze, the tools' default map: beside an installed tool (PREFIX/share/nbv_explore/maps, found from the
/// running executable), else in the source tree the package was built from.
std::string defaultMapPath();

}  // namespace nbv
