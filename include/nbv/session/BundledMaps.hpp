#pragma once

#include <string>

namespace nbv
{
/// The bundled maze, the tools' default map: in the installed package (PREFIX/share/nbv_explore/maps, found from
/// the installed session library, so any program that links it finds it), else in the source tree the package was
/// built from.
std::string defaultMapPath();

}  // namespace nbv
