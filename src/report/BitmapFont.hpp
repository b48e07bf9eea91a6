#pragma once

#include <cstdint>

namespace nbv
{
/// A 5 x 7 dot font for figure labels: seven rows per glyph, bit 4 the leftmost dot. Lower case prints as upper case;
/// characters without a glyph print as a blank.
const std::uint8_t *glyphRows(char character);
constexpr int kGlyphWidth = 5;
constexpr int kGlyphHeight = 7;
constexpr int kGlyphAdvance = 6;

}  // namespace nbv
