#include "nbv/report/MapRenderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace nbv
{
namespace
{
constexpr Rgb kUnknown{205, 205, 205};
constexpr Rgb kFree{255, 255, 255};
constexpr Rgb kOccupied{0, 0, 0};
constexpr Rgb kPath{30, 80, 230};
constexpr Rgb kGoal{220, 30, 30};
constexpr Rgb kStart{30, 170, 60};
constexpr Rgb kEnd{245, 200, 0};
constexpr Rgb kInk{20, 20, 20};
constexpr Rgb kGrid{225, 225, 225};
constexpr int kMargin = 16;
constexpr int kTextScale = 2;

/// Maps world coordinates onto the map area of the picture (y up in the world, down in the image).
struct MapView
{
    const GridGeometry &grid;
    int pixels_per_cell;
    int left;
    int top;

    double x(double x_m) const { return left + (x_m - grid.origin().x()) / grid.resolution() * pixels_per_cell; }
    double y(double y_m) const
    {
        return top + (grid.height() - (y_m - grid.origin().y()) / grid.resolution()) * pixels_per_cell;
    }
};

void drawMapCells(Image &image, const OccupancyMap &map, const MapView &view)
{
    const GridGeometry &grid = map.geometry();
    for (int row = 0; row < grid.height(); ++row)
        for (int column = 0; column < grid.width(); ++column)
        {
            const CellState state = map.state(Index(column, row));
            const Rgb colour = state == CellState::Unknown ? kUnknown : state == CellState::Free ? kFree : kOccupied;
            const int x0 = view.left + column * view.pixels_per_cell;
            const int y0 = view.top + (grid.height() - 1 - row) * view.pixels_per_cell;
            image.fillRect(x0, y0, x0 + view.pixels_per_cell - 1, y0 + view.pixels_per_cell - 1, colour);
        }
}

void drawMarker(Image &image, double x, double y, Rgb colour)
{
    image.fillCircle(x, y, 7.0, kInk);
    image.fillCircle(x, y, 5.5, colour);
}

void drawLegend(Image &image, int left, int top)
{
    struct Entry
    {
        const char *label;
        Rgb colour;
        int kind;  // 0 swatch, 1 line, 2 dot, 3 marker
    };
    const Entry entries[] = {{"free", kFree, 0},           {"occupied", kOccupied, 0}, {"unknown", kUnknown, 0},
                             {"path", kPath, 1},           {"NBV goal", kGoal, 2},     {"start", kStart, 3},
                             {"end (final pose)", kEnd, 3}};
    int y = top;
    for (const Entry &entry : entries)
    {
        const int cy = y + 7;
        if (entry.kind == 0)
        {
            image.fillRect(left, y, left + 20, y + 14, kInk);
            image.fillRect(left + 1, y + 1, left + 19, y + 13, entry.colour);
        }
        else if (entry.kind == 1)
            image.drawLine(left, cy, left + 20, cy, entry.colour, 3);
        else if (entry.kind == 2)
            image.fillCircle(left + 10, cy, 3.5, entry.colour);
        else
            drawMarker(image, left + 10, cy, entry.colour);
        image.drawText(left + 30, y, entry.label, kInk, kTextScale);
        y += 26;
    }
}

void drawScaleBar(Image &image, const MapView &view, int left, int bottom)
{
    const double metres_per_pixel = view.grid.resolution() / view.pixels_per_cell;
    double bar_m = 1.0;
    for (double candidate : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0})
        if (candidate / metres_per_pixel <= 0.3 * view.grid.width() * view.pixels_per_cell)
            bar_m = candidate;
    const int bar_px = static_cast<int>(std::lround(bar_m / metres_per_pixel));
    image.fillRect(left, bottom - 6, left + bar_px, bottom, kInk);
    char label[32];
    std::snprintf(label, sizeof label, "%g m", bar_m);
    image.drawText(left, bottom - 26, label, kInk, kTextScale);
}

/// A round tick spacing (1, 2 or 5 times a power of ten) that gives four to ten ticks up to `range`.
double niceStep(double range)
{
    const double magnitude = std::pow(10.0, std::floor(std::log10(range / 5.0)));
    for (double factor : {1.0, 2.0, 5.0, 10.0})
        if (range / (factor * magnitude) <= 10.0)
            return factor * magnitude;
    return 10.0 * magnitude;
}

}  // namespace

Image renderEpisodeMap(const OccupancyMap &map, const EpisodeResult &result, const std::string &title)
{
    const GridGeometry &grid = map.geometry();
    const int longest_side = std::max(grid.width(), grid.height());
    const int pixels_per_cell = std::max(1, (800 + longest_side - 1) / longest_side);
    const int map_width = grid.width() * pixels_per_cell;
    const int map_height = grid.height() * pixels_per_cell;
    const int legend_width = 260;
    const int title_height = 40;
    Image image(map_width + legend_width + 3 * kMargin, std::max(map_height, 260) + title_height + 2 * kMargin);
    const MapView view{grid, pixels_per_cell, kMargin, kMargin + title_height};

    image.drawText(kMargin, kMargin, title, kInk, kTextScale);
    drawMapCells(image, map, view);
    for (std::size_t i = 1; i < result.trajectory.size(); ++i)
        image.drawLine(view.x(result.trajectory[i - 1].x_m), view.y(result.trajectory[i - 1].y_m),
                       view.x(result.trajectory[i].x_m), view.y(result.trajectory[i].y_m), kPath, 2);
    for (const Position &goal : result.goals)
        image.fillCircle(view.x(goal.x()), view.y(goal.y()), 3.5, kGoal);
    if (!result.trajectory.empty())
    {
        drawMarker(image, view.x(result.trajectory.front().x_m), view.y(result.trajectory.front().y_m), kStart);
        drawMarker(image, view.x(result.trajectory.back().x_m), view.y(result.trajectory.back().y_m), kEnd);
    }
    const int legend_left = map_width + 2 * kMargin;
    drawLegend(image, legend_left, kMargin + title_height);
    drawScaleBar(image, view, legend_left, kMargin + title_height + map_height);
    return image;
}

Image renderCoveragePlot(const EpisodeResult &result, const std::string &title)
{
    constexpr int kWidth = 900, kHeight = 540, kLeft = 90, kRight = 30, kTop = 80, kBottom = 60;
    Image image(kWidth, kHeight);
    const double max_time = std::max(1.0, result.coverage_log.empty() ? 1.0 : result.coverage_log.back().time_s);
    const double max_area = std::max(1.0, result.observable_area_m2);
    const auto px = [&](double t) { return kLeft + t / max_time * (kWidth - kLeft - kRight); };
    const auto py = [&](double a) { return kHeight - kBottom - a / max_area * (kHeight - kTop - kBottom); };

    image.drawText(kLeft, 12, title, kInk, kTextScale);
    image.drawText(kLeft - 60, kTop - 30, "explored area (m^2)", kInk, kTextScale);
    char label[32];
    for (double area = 0.0; area <= max_area; area += niceStep(max_area))
    {
        image.drawLine(kLeft, py(area), kWidth - kRight, py(area), kGrid);
        std::snprintf(label, sizeof label, "%.0f", area);
        image.drawText(kLeft - 10 - Image::textWidth(label, kTextScale), static_cast<int>(py(area)) - 7, label, kInk,
                       kTextScale);
    }
    for (double time = 0.0; time <= max_time; time += niceStep(max_time))
    {
        image.drawLine(px(time), kTop, px(time), kHeight - kBottom, kGrid);
        std::snprintf(label, sizeof label, "%.0f", time);
        image.drawText(static_cast<int>(px(time)) - Image::textWidth(label, kTextScale) / 2, kHeight - kBottom + 10,
                       label, kInk, kTextScale);
    }
    for (const ThresholdResult &threshold : result.thresholds)
        for (double t = 0.0; t < max_time; t += max_time / 60.0)
            image.drawLine(px(t), py(threshold.area_m2), px(std::min(max_time, t + max_time / 120.0)),
                           py(threshold.area_m2), kGoal);
    for (std::size_t i = 1; i < result.coverage_log.size(); ++i)
        image.drawLine(px(result.coverage_log[i - 1].time_s), py(result.coverage_log[i - 1].explored_m2),
                       px(result.coverage_log[i].time_s), py(result.coverage_log[i].explored_m2), kPath, 3);
    image.drawLine(kLeft, kTop, kLeft, kHeight - kBottom, kInk, 2);
    image.drawLine(kLeft, kHeight - kBottom, kWidth - kRight, kHeight - kBottom, kInk, 2);
    image.drawText(kWidth / 2 - 100, kHeight - 25, "simulated time (s)", kInk, kTextScale);
    return image;
}

}  // namespace nbv
