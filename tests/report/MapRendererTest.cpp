#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "TestMaps.hpp"
#include "nbv/report/MapRenderer.hpp"

// The pictures are checked at pixels whose place follows from the layout: a 16-pixel margin, a 40-pixel title band
// above the map, 800 pixels for the map's longest side in whole pixels per cell, the legend right of the map.

namespace
{
constexpr int kMapLeft = 16;
constexpr int kMapTop = 56;
constexpr int kPixelsPerCell = 20;  // 800 / 40 columns
constexpr int kLegendLeft = 40 * kPixelsPerCell + 2 * kMapLeft;

/// 40 x 20 cells of 0.25 m: free columns 0-19, a wall over columns 20-23, unknown beyond.
nbv::OccupancyMap testMap()
{
    return nbv_test::mapFromRows(std::vector<std::string>(20, std::string(20, '.') + "####" + std::string(16, '?')),
                                 0.25);
}

/// The middle pixel of cell (column, row), row 0 at the bottom of the map.
std::pair<int, int> cellCentre(int column, int row)
{
    return {kMapLeft + column * kPixelsPerCell + kPixelsPerCell / 2,
            kMapTop + (19 - row) * kPixelsPerCell + kPixelsPerCell / 2};
}

/// A drive up the free half (x = 1 m, from y = 1 m to 4 m) towards one goal.
nbv::EpisodeResult drive()
{
    nbv::EpisodeResult result;
    for (int i = 0; i <= 30; ++i)
        result.trajectory.push_back(nbv::Pose2{1.0, 1.0 + 0.1 * i, 0.0});
    result.goals = {nbv::Position(3.0, 2.5)};
    return result;
}

bool operator==(nbv::Rgb a, nbv::Rgb b)
{
    return a.r == b.r && a.g == b.g && a.b == b.b;
}

::testing::AssertionResult colourAt(const nbv::Image &image, int x, int y, nbv::Rgb expected)
{
    const nbv::Rgb actual = image.at(x, y);
    if (actual == expected)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "pixel (" << x << ", " << y << ") is (" << int{actual.r} << ", "
                                         << int{actual.g} << ", " << int{actual.b} << "), expected (" << int{expected.r}
                                         << ", " << int{expected.g} << ", " << int{expected.b} << ")";
}

/// Pixels darker than mid-grey in the rectangle: text drawn there, whatever the font.
int darkPixels(const nbv::Image &image, int left, int top, int right, int bottom)
{
    int count = 0;
    for (int y = top; y < bottom; ++y)
        for (int x = left; x < right; ++x)
            if (image.at(x, y).r + image.at(x, y).g + image.at(x, y).b < 3 * 128)
                ++count;
    return count;
}

const nbv::Rgb kWhite{255, 255, 255};
const nbv::Rgb kBlack{0, 0, 0};
const nbv::Rgb kUnknownGrey{205, 205, 205};
const nbv::Rgb kPathBlue{30, 80, 230};
const nbv::Rgb kGoalRed{220, 30, 30};
const nbv::Rgb kStartGreen{30, 170, 60};
const nbv::Rgb kEndYellow{245, 200, 0};

}  // namespace

TEST(MapRenderer, DrawsTheCellsPixelExactWithThePathAndTheMarkers)
{
    const nbv::Image image = nbv::renderEpisodeMap(testMap(), drive(), "test map");
    EXPECT_EQ(image.width(), 40 * kPixelsPerCell + 260 + 3 * kMapLeft);
    EXPECT_EQ(image.height(), 20 * kPixelsPerCell + 40 + 2 * kMapLeft);

    const auto [free_x, free_y] = cellCentre(10, 10);
    EXPECT_TRUE(colourAt(image, free_x, free_y, kWhite));
    const auto [wall_x, wall_y] = cellCentre(21, 10);
    EXPECT_TRUE(colourAt(image, wall_x, wall_y, kBlack));
    const auto [unknown_x, unknown_y] = cellCentre(30, 10);
    EXPECT_TRUE(colourAt(image, unknown_x, unknown_y, kUnknownGrey));
    // Scaled nearest-neighbour: the last pixel of the free cell and the first of the wall keep their colours.
    const int wall_left = kMapLeft + 20 * kPixelsPerCell;
    EXPECT_TRUE(colourAt(image, wall_left - 1, free_y, kWhite));
    EXPECT_TRUE(colourAt(image, wall_left, free_y, kBlack));
    EXPECT_TRUE(colourAt(image, kMapLeft, kMapTop, kWhite));  // the top-left corner of cell (0, 19)

    // x = 1 m is pixel column 16 + 4 cells; the 2-pixel path covers the columns either side of it.
    const int path_x = kMapLeft + 4 * kPixelsPerCell;
    EXPECT_TRUE(colourAt(image, path_x, cellCentre(4, 10).second, kPathBlue));
    EXPECT_TRUE(colourAt(image, path_x, kMapTop + 16 * kPixelsPerCell, kStartGreen));  // y = 1 m
    EXPECT_TRUE(colourAt(image, path_x, kMapTop + 4 * kPixelsPerCell, kEndYellow));    // y = 4 m
    EXPECT_TRUE(colourAt(image, kMapLeft + 12 * kPixelsPerCell, kMapTop + 10 * kPixelsPerCell, kGoalRed));
}

TEST(MapRenderer, DrawsTheLegendAndTheTitle)
{
    const nbv::Image image = nbv::renderEpisodeMap(testMap(), drive(), "test map");
    // Entries 26 pixels apart: free, occupied, unknown swatches, then the path's line.
    EXPECT_TRUE(colourAt(image, kLegendLeft + 10, kMapTop + 7, kWhite));
    EXPECT_TRUE(colourAt(image, kLegendLeft, kMapTop + 7, nbv::Rgb{20, 20, 20}));  // the swatch's outline
    EXPECT_TRUE(colourAt(image, kLegendLeft + 10, kMapTop + 26 + 7, kBlack));
    EXPECT_TRUE(colourAt(image, kLegendLeft + 10, kMapTop + 52 + 7, kUnknownGrey));
    EXPECT_TRUE(colourAt(image, kLegendLeft + 10, kMapTop + 78 + 7, kPathBlue));
    EXPECT_TRUE(colourAt(image, kLegendLeft + 10, kMapTop + 104 + 7, kGoalRed));
    EXPECT_TRUE(colourAt(image, kLegendLeft + 10, kMapTop + 130 + 7, kStartGreen));
    EXPECT_TRUE(colourAt(image, kLegendLeft + 10, kMapTop + 156 + 7, kEndYellow));
    // The labels and the title are text: dark pixels where they are, none in the empty band between them.
    EXPECT_GT(darkPixels(image, kLegendLeft + 30, kMapTop, kLegendLeft + 200, kMapTop + 15), 10);
    EXPECT_GT(darkPixels(image, kMapLeft, kMapLeft, kMapLeft + 200, kMapLeft + 20), 20);
    EXPECT_EQ(darkPixels(image, kLegendLeft, kMapTop + 190, kLegendLeft + 200, kMapTop + 300), 0);
}

TEST(MapRenderer, DrawsEachRobotOfATeamInItsOwnColour)
{
    nbv::EpisodeResult result = drive();
    result.robots.resize(2);
    result.robots[0].record.trajectory = result.trajectory;
    for (int i = 0; i <= 30; ++i)  // the second robot up x = 3 m
        result.robots[1].record.trajectory.push_back(nbv::Pose2{3.0, 1.0 + 0.1 * i, 0.0});
    const nbv::Image image = nbv::renderEpisodeMap(testMap(), result, "team");
    const nbv::Rgb kSecondOrange{230, 159, 0};
    EXPECT_TRUE(colourAt(image, kMapLeft + 4 * kPixelsPerCell, cellCentre(4, 10).second, kPathBlue));
    EXPECT_TRUE(colourAt(image, kMapLeft + 12 * kPixelsPerCell, cellCentre(12, 10).second, kSecondOrange));
    // The legend names each robot's path: the first robot's line, then the second's.
    EXPECT_TRUE(colourAt(image, kLegendLeft + 10, kMapTop + 78 + 7, kPathBlue));
    EXPECT_TRUE(colourAt(image, kLegendLeft + 10, kMapTop + 104 + 7, kSecondOrange));
}

TEST(MapRenderer, DrawsAReferenceRouteOverTheGroundTruth)
{
    // The test map's cells as a world (unknown is free there), a route up x = 1 m with a viewpoint half way.
    const nbv::World world = nbv_test::worldFromRows(
        std::vector<std::string>(20, std::string(20, '.') + "####" + std::string(16, '.')), 0.25);
    nbv::ReferenceRoute route;
    route.path = {nbv::Position(1.0, 1.0), nbv::Position(1.0, 4.0)};
    route.viewpoints = {nbv::Position(1.0, 1.0), nbv::Position(3.0, 2.5), nbv::Position(1.0, 4.0)};
    const nbv::Image image = nbv::renderReferenceRoute(world, route, "reference route");
    EXPECT_EQ(image.width(), 40 * kPixelsPerCell + 260 + 3 * kMapLeft);
    const auto [wall_x, wall_y] = cellCentre(21, 10);
    EXPECT_TRUE(colourAt(image, wall_x, wall_y, kBlack));
    const auto [beyond_x, beyond_y] = cellCentre(30, 10);
    EXPECT_TRUE(colourAt(image, beyond_x, beyond_y, kWhite));
    const int path_x = kMapLeft + 4 * kPixelsPerCell;
    EXPECT_TRUE(colourAt(image, path_x, cellCentre(4, 10).second, kPathBlue));
    EXPECT_TRUE(colourAt(image, path_x, kMapTop + 16 * kPixelsPerCell, kStartGreen));
    EXPECT_TRUE(colourAt(image, path_x, kMapTop + 4 * kPixelsPerCell, kEndYellow));
    EXPECT_TRUE(colourAt(image, kMapLeft + 12 * kPixelsPerCell, kMapTop + 10 * kPixelsPerCell, kGoalRed));
    // Its legend: free and wall swatches, then the route's line.
    EXPECT_TRUE(colourAt(image, kLegendLeft + 10, kMapTop + 26 + 7, kBlack));
    EXPECT_TRUE(colourAt(image, kLegendLeft + 10, kMapTop + 52 + 7, kPathBlue));
}

TEST(MapRenderer, PlotsCoverageWithItsThresholds)
{
    nbv::EpisodeResult result;
    result.observable_area_m2 = 100.0;
    for (int t = 0; t <= 100; ++t)
        result.coverage_log.push_back(nbv::CoverageSample{static_cast<double>(t), static_cast<double>(t), 0.0});
    nbv::ThresholdResult half;
    half.label = "50 %";
    half.area_m2 = 50.0;
    half.reached = true;
    half.time_s = 50.0;
    result.thresholds = {half};
    const nbv::Image image = nbv::renderCoveragePlot(result, "coverage");
    EXPECT_EQ(image.width(), 900);
    EXPECT_EQ(image.height(), 540);
    // The plot spans x 90-870 and y 80-480: 50 m^2 is row 280, reached at column 480 (its dot).
    EXPECT_TRUE(colourAt(image, 480, 280, kGoalRed));
    int red_in_row = 0;
    for (int x = 100; x < 860; ++x)
        red_in_row += image.at(x, 280) == kGoalRed ? 1 : 0;
    EXPECT_GT(red_in_row, 200);                            // the dashed line
    EXPECT_GT(darkPixels(image, 600, 285, 870, 300), 0);   // its label, right end, below the line
    EXPECT_TRUE(colourAt(image, 285, 379, kPathBlue));     // the curve at t = 25 s (y 380)
    EXPECT_GT(darkPixels(image, 40, 475, 88, 490), 0);     // the y tick label "0"
    EXPECT_GT(darkPixels(image, 380, 510, 560, 530), 10);  // "simulated time (s)"
}
