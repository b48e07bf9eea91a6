#pragma once

#include <cairo.h>

#include <string>
#include <vector>

#include "nbv/report/Image.hpp"

namespace nbv
{
/// A point in pixel coordinates (x right, y down; pixel (i, j) covers [i, i + 1) x [j, j + 1)).
struct PixelPoint
{
    double x{0.0};  ///< columns from the left edge
    double y{0.0};  ///< rows from the top edge
};

/// Where text sits relative to the x given to Canvas::text().
enum class TextAlign
{
    Left,
    Centre,
    Right
};

/// A Cairo image surface with the few drawing calls the figures need: anti-aliased lines and disks, pixel-exact
/// rasters, and text in a real font (fontconfig's "sans-serif"; Cairo's built-in font when none is installed).
class Canvas
{
public:
    /// A `width_px` x `height_px` canvas filled with `background`.
    Canvas(int width_px, int height_px, Rgb background);
    ~Canvas();
    Canvas(const Canvas &) = delete;
    Canvas &operator=(const Canvas &) = delete;

    /// A filled axis-aligned rectangle.
    void fillRect(double left, double top, double width_px, double height_px, Rgb colour);
    /// A straight line; dashed with `dash_px` long dashes and gaps when dash_px > 0.
    void line(PixelPoint from, PixelPoint to, Rgb colour, double width_px, double dash_px = 0.0);
    /// A connected line through `points`, with round joins and caps so that the turns of a path stay smooth.
    void polyline(const std::vector<PixelPoint> &points, Rgb colour, double width_px);
    /// A filled disk.
    void disk(PixelPoint centre, double radius_px, Rgb colour);
    /// `cells` (row 0 at the top, `columns` per row) scaled by a whole `pixels_per_cell` with nearest-neighbour
    /// sampling, so that every cell is a sharp square of one colour; top-left corner at whole pixel (left, top).
    void raster(const std::vector<Rgb> &cells, int columns, int left, int top, int pixels_per_cell);
    /// Text with its baseline at `baseline_y`, `size_px` high (the font's em), bold or not.
    void text(double x, double baseline_y, const std::string &text, Rgb colour, double size_px,
              TextAlign align = TextAlign::Left, bool bold = false);
    /// The advance width of `text` in pixels as text() would draw it.
    double textWidth(const std::string &text, double size_px, bool bold = false);
    /// The canvas as an RGB image.
    Image toImage();

private:
    void selectFont(double size_px, bool bold);
    cairo_surface_t *surface_;
    /// Draws shapes and rasters.
    cairo_t *shapes_;
    /// Draws text only: a Cairo context that fails (a broken font) ignores every later call, and text must not take
    /// the map with it.
    cairo_t *text_;
};

}  // namespace nbv
