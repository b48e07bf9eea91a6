#include "Canvas.hpp"

#include <cairo.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "nbv/common/Types.hpp"

namespace nbv
{
namespace
{
void setColour(cairo_t *cr, Rgb colour)
{
    cairo_set_source_rgb(cr, colour.r / 255.0, colour.g / 255.0, colour.b / 255.0);
}

/// Cairo's RGB24 pixel: 0x00RRGGBB in a native-endian 32-bit word.
std::uint32_t packed(Rgb colour)
{
    return (std::uint32_t{colour.r} << 16) | (std::uint32_t{colour.g} << 8) | colour.b;
}

void throwOnError(cairo_status_t status, const char *what)
{
    if (status != CAIRO_STATUS_SUCCESS)
        throw std::runtime_error(std::string("cannot draw the picture: ") + what + ": " +
                                 cairo_status_to_string(status));
}

}  // namespace

Canvas::Canvas(int width_px, int height_px, Rgb background)
  : surface_(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_px, height_px))
  , shapes_(cairo_create(surface_))
  , text_(cairo_create(surface_))
{
    if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS)
    {
        const cairo_status_t status = cairo_surface_status(surface_);
        cairo_destroy(text_);
        cairo_destroy(shapes_);
        cairo_surface_destroy(surface_);
        throwOnError(status, ("a " + std::to_string(width_px) + " x " + std::to_string(height_px) + " canvas").c_str());
    }
    setColour(shapes_, background);
    cairo_paint(shapes_);
}

Canvas::~Canvas()
{
    cairo_destroy(text_);
    cairo_destroy(shapes_);
    cairo_surface_destroy(surface_);
}

void Canvas::fillRect(double left, double top, double width_px, double height_px, Rgb colour)
{
    cairo_rectangle(shapes_, left, top, width_px, height_px);
    setColour(shapes_, colour);
    cairo_fill(shapes_);
}

void Canvas::line(PixelPoint from, PixelPoint to, Rgb colour, double width_px, double dash_px)
{
    cairo_save(shapes_);
    if (dash_px > 0.0)
        cairo_set_dash(shapes_, &dash_px, 1, 0.0);
    cairo_move_to(shapes_, from.x, from.y);
    cairo_line_to(shapes_, to.x, to.y);
    setColour(shapes_, colour);
    cairo_set_line_width(shapes_, width_px);
    cairo_stroke(shapes_);
    cairo_restore(shapes_);
}

void Canvas::polyline(const std::vector<PixelPoint> &points, Rgb colour, double width_px)
{
    if (points.size() < 2)
        return;
    cairo_save(shapes_);
    cairo_move_to(shapes_, points.front().x, points.front().y);
    for (std::size_t i = 1; i < points.size(); ++i)
        cairo_line_to(shapes_, points[i].x, points[i].y);
    setColour(shapes_, colour);
    cairo_set_line_width(shapes_, width_px);
    cairo_set_line_join(shapes_, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(shapes_, CAIRO_LINE_CAP_ROUND);
    cairo_stroke(shapes_);
    cairo_restore(shapes_);
}

void Canvas::disk(PixelPoint centre, double radius_px, Rgb colour)
{
    cairo_new_sub_path(shapes_);
    cairo_arc(shapes_, centre.x, centre.y, radius_px, 0.0, 2.0 * kPi);
    setColour(shapes_, colour);
    cairo_fill(shapes_);
}

void Canvas::raster(const std::vector<Rgb> &cells, int columns, int left, int top, int pixels_per_cell)
{
    if (columns <= 0 || cells.empty())
        return;
    const int rows = static_cast<int>(cells.size() / static_cast<std::size_t>(columns));
    cairo_surface_t *grid = cairo_image_surface_create(CAIRO_FORMAT_RGB24, columns, rows);
    if (const cairo_status_t status = cairo_surface_status(grid); status != CAIRO_STATUS_SUCCESS)
    {
        cairo_surface_destroy(grid);
        throwOnError(status, "the map raster");
    }
    cairo_surface_flush(grid);
    unsigned char *data = cairo_image_surface_get_data(grid);
    const int stride = cairo_image_surface_get_stride(grid);
    for (int row = 0; row < rows; ++row)
    {
        auto *pixels = reinterpret_cast<std::uint32_t *>(data + static_cast<std::ptrdiff_t>(row) * stride);
        for (int column = 0; column < columns; ++column)
            pixels[column] = packed(cells[static_cast<std::size_t>(row) * columns + column]);
    }
    cairo_surface_mark_dirty(grid);

    cairo_save(shapes_);
    cairo_translate(shapes_, left, top);
    cairo_scale(shapes_, pixels_per_cell, pixels_per_cell);
    cairo_set_source_surface(shapes_, grid, 0.0, 0.0);
    // The default filter would blend neighbouring cells into grey seams; a map's cells are meant to be seen.
    cairo_pattern_set_filter(cairo_get_source(shapes_), CAIRO_FILTER_NEAREST);
    cairo_rectangle(shapes_, 0.0, 0.0, columns, rows);
    cairo_fill(shapes_);
    cairo_restore(shapes_);
    cairo_surface_destroy(grid);
}

void Canvas::selectFont(double size_px, bool bold)
{
    cairo_select_font_face(text_, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(text_, size_px);
}

void Canvas::text(double x, double baseline_y, const std::string &text, Rgb colour, double size_px, TextAlign align,
                  bool bold)
{
    selectFont(size_px, bold);
    cairo_text_extents_t extents;
    cairo_text_extents(text_, text.c_str(), &extents);
    const double shift = align == TextAlign::Left     ? 0.0
                         : align == TextAlign::Centre ? extents.x_advance / 2.0
                                                      : extents.x_advance;
    setColour(text_, colour);
    cairo_move_to(text_, x - shift, baseline_y);
    cairo_show_text(text_, text.c_str());
}

double Canvas::textWidth(const std::string &text, double size_px, bool bold)
{
    selectFont(size_px, bold);
    cairo_text_extents_t extents;
    cairo_text_extents(text_, text.c_str(), &extents);
    // A failed context reports zero extents, which lays the labels out as if they were empty: they are not drawn.
    return extents.x_advance;
}

Image Canvas::toImage()
{
    cairo_surface_flush(surface_);
    const int width = cairo_image_surface_get_width(surface_);
    const int height = cairo_image_surface_get_height(surface_);
    const unsigned char *data = cairo_image_surface_get_data(surface_);
    const int stride = cairo_image_surface_get_stride(surface_);
    Image image(width, height);
    for (int y = 0; y < height; ++y)
    {
        const auto *pixels = reinterpret_cast<const std::uint32_t *>(data + static_cast<std::ptrdiff_t>(y) * stride);
        for (int x = 0; x < width; ++x)
            image.set(x, y,
                      Rgb{static_cast<std::uint8_t>(pixels[x] >> 16), static_cast<std::uint8_t>(pixels[x] >> 8),
                          static_cast<std::uint8_t>(pixels[x])});
    }
    return image;
}

}  // namespace nbv
