#include "nbv/report/MapRenderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "Canvas.hpp"

namespace nbv
{
namespace
{
constexpr Rgb kUnknown{205, 205, 205};
constexpr Rgb kFree{255, 255, 255};
constexpr Rgb kOccupied{0, 0, 0};
constexpr Rgb kPath{30, 80, 230};
/// The paths of a team's robots, robot 0's the one robot's blue (after Okabe and Ito's colour-blind-safe palette).
constexpr Rgb kTeamPaths[] = {kPath,          {230, 159, 0}, {204, 121, 167}, {0, 158, 115},
                              {86, 180, 233}, {213, 94, 0},  {120, 90, 50},   {90, 90, 90}};
constexpr Rgb kGoal{220, 30, 30};
constexpr Rgb kStart{30, 170, 60};
constexpr Rgb kEnd{245, 200, 0};
constexpr Rgb kInk{20, 20, 20};
constexpr Rgb kGrid{225, 225, 225};
constexpr int kMargin = 16;
constexpr double kTitlePx = 17.0;
constexpr double kLabelPx = 14.0;
/// From the top of a line of kLabelPx text to its baseline, so that labels sit where the old 14-pixel font's did.
constexpr double kLabelBaselinePx = 12.0;

/// Maps world coordinates onto the map area of the picture (y up in the world, down in the image).
struct MapView
{
    const GridGeometry &grid;
    int pixels_per_cell;
    int left;
    int top;

    PixelPoint at(double x_m, double y_m) const
    {
        return {left + (x_m - grid.origin().x()) / grid.resolution() * pixels_per_cell,
                top + (grid.height() - (y_m - grid.origin().y()) / grid.resolution()) * pixels_per_cell};
    }
};

/// Fills the map area with one colour per cell, `colourOf(cell)`.
template <typename ColourOf>
void drawCells(Canvas &canvas, const GridGeometry &grid, const MapView &view, ColourOf &&colourOf)
{
    std::vector<Rgb> cells;
    cells.reserve(static_cast<std::size_t>(grid.width()) * grid.height());
    for (int row = grid.height() - 1; row >= 0; --row)  // the image's top row is the map's last
        for (int column = 0; column < grid.width(); ++column)
            cells.push_back(colourOf(Index(column, row)));
    canvas.raster(cells, grid.width(), view.left, view.top, view.pixels_per_cell);
}

void drawMapCells(Canvas &canvas, const OccupancyMap &map, const MapView &view)
{
    drawCells(canvas, map.geometry(), view,
              [&](const Index &cell)
              {
                  const CellState state = map.state(cell);
                  return state == CellState::Unknown ? kUnknown : state == CellState::Free ? kFree : kOccupied;
              });
}

void drawMarker(Canvas &canvas, PixelPoint centre, Rgb colour)
{
    canvas.disk(centre, 7.0, kInk);
    canvas.disk(centre, 5.5, colour);
}

/// One line of a legend.
struct LegendEntry
{
    std::string label;
    Rgb colour;
    int kind;  // 0 swatch, 1 line, 2 dot, 3 marker
};

void drawLegend(Canvas &canvas, int left, int top, const std::vector<LegendEntry> &entries)
{
    int y = top;
    for (const LegendEntry &entry : entries)
    {
        const PixelPoint centre{left + 10.5, y + 7.5};
        if (entry.kind == 0)
        {
            canvas.fillRect(left, y, 21, 15, kInk);
            canvas.fillRect(left + 1, y + 1, 19, 13, entry.colour);
        }
        else if (entry.kind == 1)
            canvas.line({static_cast<double>(left), centre.y}, {left + 21.0, centre.y}, entry.colour, 3.0);
        else if (entry.kind == 2)
            canvas.disk(centre, 3.5, entry.colour);
        else
            drawMarker(canvas, centre, entry.colour);
        canvas.text(left + 30, y + kLabelBaselinePx, entry.label, kInk, kLabelPx);
        y += 26;
    }
}

/// A bar of a round length, at most 0.3 of the map's width and `max_px` (the room beside the map) long.
void drawScaleBar(Canvas &canvas, const MapView &view, int left, int bottom, int max_px)
{
    const double metres_per_pixel = view.grid.resolution() / view.pixels_per_cell;
    const double longest_px = std::min(0.3 * view.grid.width() * view.pixels_per_cell, static_cast<double>(max_px));
    double bar_m = 0.1;
    for (double candidate : {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0})
        if (candidate / metres_per_pixel <= longest_px)
            bar_m = candidate;
    const double bar_px = std::round(bar_m / metres_per_pixel);
    canvas.fillRect(left, bottom - 6, bar_px, 6, kInk);
    char label[32];
    std::snprintf(label, sizeof label, "%g m", bar_m);
    canvas.text(left, bottom - 12, label, kInk, kLabelPx);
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

/// The ticks 0, step, 2 step, ... up to `range`, counted rather than summed so that no rounding drops the last.
std::vector<double> ticks(double range)
{
    const double step = niceStep(range);
    std::vector<double> values;
    for (int i = 0; i * step <= range * (1.0 + 1e-9); ++i)
        values.push_back(i * step);
    return values;
}

/// The middle of the pixel row or column that holds `coordinate`, where a one-pixel line is sharp rather than
/// smeared over two.
double pixelCentre(double coordinate)
{
    return std::floor(coordinate) + 0.5;
}

/// A threshold's label as the plot shows it: "90 % (1030 m²), reached at 412 s" or "120 m², not reached".
std::string thresholdLabel(const ThresholdResult &threshold)
{
    std::string label = threshold.label;
    const std::size_t caret = label.find("m^2");
    char text[96];
    if (caret != std::string::npos)
        label.replace(caret, 3, "m\u00b2");
    else  // a percentage: its area is what the axis shows
    {
        std::snprintf(text, sizeof text, " (%.0f m\u00b2)", threshold.area_m2);
        label += text;
    }
    if (threshold.reached)
        std::snprintf(text, sizeof text, ", reached at %.0f s", threshold.time_s);
    else
        std::snprintf(text, sizeof text, ", not reached");
    return label + text;
}

/// The layout of a map picture: the title on top, the map below it at whole pixels per cell (about 800 pixels on its
/// longer side), the legend and the scale bar to its right.
struct MapPicture
{
    explicit MapPicture(const GridGeometry &grid)
      : pixels_per_cell(
            std::max(1, (800 + std::max(grid.width(), grid.height()) - 1) / std::max(grid.width(), grid.height())))
      , map_width(grid.width() * pixels_per_cell)
      , map_height(grid.height() * pixels_per_cell)
      , canvas(map_width + kLegendWidth + 3 * kMargin, std::max(map_height, 260) + kTitleHeight + 2 * kMargin, kFree)
      , view{grid, pixels_per_cell, kMargin, kMargin + kTitleHeight}
    {
    }

    void drawTitle(const std::string &title)
    {
        canvas.text(kMargin, kMargin + 14, title, kInk, kTitlePx, TextAlign::Left, true);
    }
    /// The path in `colour`, the goals as red dots, a start marker at its first point and an end marker at its last.
    void drawPath(const std::vector<Position> &path_m, const std::vector<Position> &goals_m, const Rgb &colour = kPath)
    {
        std::vector<PixelPoint> path;
        path.reserve(path_m.size());
        for (const Position &point : path_m)
            path.push_back(view.at(point.x(), point.y()));
        canvas.polyline(path, colour, 2.0);
        for (const Position &goal : goals_m)
            canvas.disk(view.at(goal.x(), goal.y()), 3.5, kGoal);
        if (!path.empty())
        {
            drawMarker(canvas, path.front(), kStart);
            drawMarker(canvas, path.back(), kEnd);
        }
    }
    void drawLegendAndScale(const std::vector<LegendEntry> &entries)
    {
        const int legend_left = map_width + 2 * kMargin;
        drawLegend(canvas, legend_left, kMargin + kTitleHeight, entries);
        drawScaleBar(canvas, view, legend_left, kMargin + kTitleHeight + map_height, kLegendWidth);
    }

    static constexpr int kLegendWidth = 260;
    static constexpr int kTitleHeight = 40;
    int pixels_per_cell;
    int map_width;
    int map_height;
    Canvas canvas;
    MapView view;
};

}  // namespace

Image renderEpisodeMap(const OccupancyMap &map, const EpisodeResult &result, const std::string &title)
{
    MapPicture picture(map.geometry());
    picture.drawTitle(title);
    drawMapCells(picture.canvas, map, picture.view);
    const auto positions = [](const std::vector<Pose2> &trajectory)
    {
        std::vector<Position> path;
        path.reserve(trajectory.size());
        for (const Pose2 &pose : trajectory)
            path.push_back(pose.position());
        return path;
    };
    std::vector<LegendEntry> legend{{"free", kFree, 0}, {"occupied", kOccupied, 0}, {"unknown", kUnknown, 0}};
    if (result.robots.size() <= 1)
    {
        picture.drawPath(positions(result.trajectory), result.goals);
        legend.push_back({"path", kPath, 1});
    }
    else
        for (std::size_t robot = 0; robot < result.robots.size(); ++robot)
        {
            const Rgb &colour = kTeamPaths[robot % std::size(kTeamPaths)];
            const AgentRecord &record = result.robots[robot].record;
            picture.drawPath(positions(record.trajectory), record.goals, colour);
            legend.push_back({"robot " + std::to_string(robot) + " path", colour, 1});
        }
    legend.insert(legend.end(), {{"NBV goal", kGoal, 2}, {"start", kStart, 3}, {"end (final pose)", kEnd, 3}});
    picture.drawLegendAndScale(legend);
    return picture.canvas.toImage();
}

Image renderReferenceRoute(const World &world, const ReferenceRoute &route, const std::string &title)
{
    MapPicture picture(world.geometry());
    picture.drawTitle(title);
    drawCells(picture.canvas, world.geometry(), picture.view,
              [&](const Index &cell) { return world.isWall(cell) ? kOccupied : kFree; });
    picture.drawPath(route.path, route.viewpoints);
    picture.drawLegendAndScale({{"free", kFree, 0},
                                {"wall", kOccupied, 0},
                                {"reference route", kPath, 1},
                                {"viewpoint", kGoal, 2},
                                {"start", kStart, 3},
                                {"last viewpoint", kEnd, 3}});
    return picture.canvas.toImage();
}

Image renderCoveragePlot(const EpisodeResult &result, const std::string &title)
{
    constexpr int kWidth = 900, kHeight = 540, kLeft = 90, kRight = 30, kTop = 80, kBottom = 60;
    Canvas canvas(kWidth, kHeight, kFree);
    const double max_time = std::max(1.0, result.coverage_log.empty() ? 1.0 : result.coverage_log.back().time_s);
    const double max_area = std::max(1.0, result.observable_area_m2);
    const auto px = [&](double t) { return kLeft + t / max_time * (kWidth - kLeft - kRight); };
    const auto py = [&](double a) { return kHeight - kBottom - a / max_area * (kHeight - kTop - kBottom); };

    canvas.text(kLeft, 12 + 14, title, kInk, kTitlePx, TextAlign::Left, true);
    canvas.text(kLeft - 60, kTop - 30 + kLabelBaselinePx, "explored area (m\u00b2)", kInk, kLabelPx);
    char label[32];
    for (double area : ticks(max_area))
    {
        const double y = pixelCentre(py(area));
        canvas.line({kLeft, y}, {kWidth - kRight, y}, kGrid, 1.0);
        std::snprintf(label, sizeof label, "%g", area);
        canvas.text(kLeft - 10, y + 5, label, kInk, kLabelPx, TextAlign::Right);
    }
    for (double time : ticks(max_time))
    {
        const double x = pixelCentre(px(time));
        canvas.line({x, kTop}, {x, kHeight - kBottom}, kGrid, 1.0);
        std::snprintf(label, sizeof label, "%g", time);
        canvas.text(x, kHeight - kBottom + 10 + kLabelBaselinePx, label, kInk, kLabelPx, TextAlign::Centre);
    }
    // Each label sits at the right end of its line where the curve is not: below the line once the curve has
    // crossed it, above it when the curve never got there.
    for (const ThresholdResult &threshold : result.thresholds)
    {
        const double y = std::round(py(threshold.area_m2));  // two whole pixel rows: sharp dashes
        canvas.line({kLeft, y}, {kWidth - kRight, y}, kGoal, 2.0, 6.0);
        canvas.text(kWidth - kRight - 4, threshold.reached ? y + 16 : y - 5, thresholdLabel(threshold), kGoal,
                    kLabelPx - 1, TextAlign::Right);
    }
    std::vector<PixelPoint> curve;
    curve.reserve(result.coverage_log.size());
    for (const CoverageSample &sample : result.coverage_log)
        curve.push_back({px(sample.time_s), py(sample.explored_m2)});
    canvas.polyline(curve, kPath, 2.5);
    for (const ThresholdResult &threshold : result.thresholds)
        if (threshold.reached)
            canvas.disk({px(threshold.time_s), std::round(py(threshold.area_m2))}, 4.0, kGoal);
    canvas.line({kLeft, kTop}, {kLeft, kHeight - kBottom + 1}, kInk, 2.0);
    canvas.line({kLeft - 1, kHeight - kBottom}, {kWidth - kRight, kHeight - kBottom}, kInk, 2.0);
    canvas.text((kLeft + kWidth - kRight) / 2.0, kHeight - 25 + kLabelBaselinePx, "simulated time (s)", kInk, kLabelPx,
                TextAlign::Centre);
    return canvas.toImage();
}

}  // namespace nbv
