// Times the integration of one 720-beam scan into the map three ways, in one run:
//   OccupancyMap      this project's map (2D ray casting on the slice, per-scan de-duplication, octree writes of
//                     changed cells only)
//   PlainGrid         the floor: a bare 2D log-odds grid updated by ray casting, no octree, no de-duplication
//   OctoMapPointCloud the reference: OctoMap's own OcTree::insertPointCloud
//   BresenhamGrid     a second floor: the bare grid with integer Bresenham lines (fewer cells per beam)
// and prints OccupancyMap's time relative to the others. Target: OccupancyMap within 3x the floor.
// "Fresh" integrates into an empty map (every cell is new); "Steady" integrates the same scan again and again
// (cells saturate, as they do when a robot scans the same room for a while).

#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "nbv/common/RayTraversal.hpp"
#include "nbv/io/MapServerLoader.hpp"
#include "nbv/map/OccupancyMap.hpp"
#include "nbv/sim/LaserScanner.hpp"

namespace
{
struct Fixture
{
    nbv::WorldFile world = nbv::loadMapServerWorld(std::string(NBV_MAPS_DIR) + "/maze_20x20.yaml");
    nbv::Pose2 pose{9.0, 9.0, 0.3};
    nbv::LaserScan scan = nbv::LaserScanner().scan(world.world, pose);
    nbv::GridGeometry bounds = world.world.geometry();
};

const Fixture &fixture()
{
    static const Fixture instance;
    return instance;
}

/// The floor: a bare log-odds grid, one update per cell per beam.
class PlainGrid
{
public:
    explicit PlainGrid(const nbv::GridGeometry &grid) : grid_(grid), log_odds_(grid.cellCount(), 0.f) {}

    void insertScan(const nbv::Pose2 &pose, const nbv::LaserScan &scan)
    {
        const nbv::Position origin = pose.position();
        for (std::size_t beam = 0; beam < scan.ranges_m.size(); ++beam)
        {
            const bool hit = scan.isReturn(beam);
            const double range = hit ? scan.ranges_m[beam] : scan.range_max_m;
            const double angle = pose.yaw_rad + scan.beamAngle(beam);
            const nbv::Position end = origin + range * nbv::Position(std::cos(angle), std::sin(angle));
            std::size_t last = 0;
            const bool reached = nbv::traverseRayInGrid(grid_, origin, end,
                                                        [&](std::size_t cell)
                                                        {
                                                            log_odds_[cell] = std::max(kMin, log_odds_[cell] + kMiss);
                                                            last = cell;
                                                            return true;
                                                        });
            if (reached && hit)
                log_odds_[last] = std::min(kMax, log_odds_[last] - kMiss + kHit);
        }
    }
    float value(std::size_t cell) const { return log_odds_[cell]; }

private:
    static constexpr float kHit = 0.847298f, kMiss = -0.405465f, kMin = -2.0f, kMax = 3.5f;
    nbv::GridGeometry grid_;
    std::vector<float> log_odds_;
};

/// A second floor: the same bare grid with integer Bresenham lines, which visit one cell per step of the longer
/// axis and so skip the cells a beam only clips at a corner (fewer cells than a beam really passes).
class BresenhamGrid
{
public:
    explicit BresenhamGrid(const nbv::GridGeometry &grid) : grid_(grid), log_odds_(grid.cellCount(), 0.f) {}

    void insertScan(const nbv::Pose2 &pose, const nbv::LaserScan &scan)
    {
        const nbv::Index origin = grid_.indexOf(pose.position());
        for (std::size_t beam = 0; beam < scan.ranges_m.size(); ++beam)
        {
            const bool hit = scan.isReturn(beam);
            const double range = hit ? scan.ranges_m[beam] : scan.range_max_m;
            const double angle = pose.yaw_rad + scan.beamAngle(beam);
            const nbv::Index end =
                grid_.indexOf(pose.position() + range * nbv::Position(std::cos(angle), std::sin(angle)));
            line(origin, end, hit);
        }
    }
    float value(std::size_t cell) const { return log_odds_[cell]; }

private:
    void line(nbv::Index from, const nbv::Index &to, bool hit)
    {
        const int dx = std::abs(to.x() - from.x()), sx = from.x() < to.x() ? 1 : -1;
        const int dy = -std::abs(to.y() - from.y()), sy = from.y() < to.y() ? 1 : -1;
        int error = dx + dy;
        while (grid_.contains(from))
        {
            float &cell = log_odds_[grid_.linear(from)];
            if (from == to)
            {
                cell = hit ? std::min(kMax, cell + kHit) : std::max(kMin, cell + kMiss);
                return;
            }
            cell = std::max(kMin, cell + kMiss);
            const int doubled = 2 * error;
            if (doubled >= dy)
            {
                error += dy;
                from.x() += sx;
            }
            if (doubled <= dx)
            {
                error += dx;
                from.y() += sy;
            }
        }
    }

    static constexpr float kHit = 0.847298f, kMiss = -0.405465f, kMin = -2.0f, kMax = 3.5f;
    nbv::GridGeometry grid_;
    std::vector<float> log_odds_;
};

octomap::Pointcloud endpoints(const nbv::Pose2 &pose, const nbv::LaserScan &scan, double z_m)
{
    octomap::Pointcloud cloud;
    for (std::size_t beam = 0; beam < scan.ranges_m.size(); ++beam)
    {
        const double range = scan.isReturn(beam) ? scan.ranges_m[beam] : scan.range_max_m + 1.0;
        const double angle = pose.yaw_rad + scan.beamAngle(beam);
        cloud.push_back(static_cast<float>(pose.x_m + range * std::cos(angle)),
                        static_cast<float>(pose.y_m + range * std::sin(angle)), static_cast<float>(z_m));
    }
    return cloud;
}

void OccupancyMapFresh(benchmark::State &state)
{
    const Fixture &f = fixture();
    for (auto _ : state)
    {
        state.PauseTiming();
        nbv::OccupancyMap map(f.bounds);
        state.ResumeTiming();
        benchmark::DoNotOptimize(map.insertScan(f.pose, f.scan).size());
    }
}

void OccupancyMapSteady(benchmark::State &state)
{
    const Fixture &f = fixture();
    nbv::OccupancyMap map(f.bounds);
    for (auto _ : state)
        benchmark::DoNotOptimize(map.insertScan(f.pose, f.scan).size());
}

void PlainGridFresh(benchmark::State &state)
{
    const Fixture &f = fixture();
    for (auto _ : state)
    {
        state.PauseTiming();
        PlainGrid grid(f.bounds);
        state.ResumeTiming();
        grid.insertScan(f.pose, f.scan);
        benchmark::DoNotOptimize(grid.value(0));
    }
}

void PlainGridSteady(benchmark::State &state)
{
    const Fixture &f = fixture();
    PlainGrid grid(f.bounds);
    for (auto _ : state)
    {
        grid.insertScan(f.pose, f.scan);
        benchmark::DoNotOptimize(grid.value(0));
    }
}

void BresenhamGridSteady(benchmark::State &state)
{
    const Fixture &f = fixture();
    BresenhamGrid grid(f.bounds);
    for (auto _ : state)
    {
        grid.insertScan(f.pose, f.scan);
        benchmark::DoNotOptimize(grid.value(0));
    }
}

void OctoMapPointCloudFresh(benchmark::State &state)
{
    const Fixture &f = fixture();
    const octomap::Pointcloud cloud = endpoints(f.pose, f.scan, 0.025);
    for (auto _ : state)
    {
        state.PauseTiming();
        octomap::OcTree tree(0.05);
        state.ResumeTiming();
        tree.insertPointCloud(cloud, octomap::point3d(f.pose.x_m, f.pose.y_m, 0.025), f.scan.range_max_m);
        benchmark::DoNotOptimize(tree.size());
    }
}

void OctoMapPointCloudSteady(benchmark::State &state)
{
    const Fixture &f = fixture();
    const octomap::Pointcloud cloud = endpoints(f.pose, f.scan, 0.025);
    octomap::OcTree tree(0.05);
    for (auto _ : state)
    {
        tree.insertPointCloud(cloud, octomap::point3d(f.pose.x_m, f.pose.y_m, 0.025), f.scan.range_max_m);
        benchmark::DoNotOptimize(tree.size());
    }
}

BENCHMARK(OccupancyMapFresh)->Unit(benchmark::kMicrosecond);
BENCHMARK(PlainGridFresh)->Unit(benchmark::kMicrosecond);
BENCHMARK(OctoMapPointCloudFresh)->Unit(benchmark::kMicrosecond);
BENCHMARK(OccupancyMapSteady)->Unit(benchmark::kMicrosecond);
BENCHMARK(PlainGridSteady)->Unit(benchmark::kMicrosecond);
BENCHMARK(OctoMapPointCloudSteady)->Unit(benchmark::kMicrosecond);
BENCHMARK(BresenhamGridSteady)->Unit(benchmark::kMicrosecond);

/// Keeps each benchmark's time per iteration so that main() can print the ratios.
class RatioReporter : public benchmark::ConsoleReporter
{
public:
    void ReportRuns(const std::vector<Run> &runs) override
    {
        for (const Run &run : runs)
            seconds_[run.benchmark_name()] = run.GetAdjustedRealTime();
        ConsoleReporter::ReportRuns(runs);
    }
    void printRatios() const
    {
        for (const char *phase : {"Fresh", "Steady"})
        {
            const std::string suffix(phase);
            if (!seconds_.count("OccupancyMap" + suffix) || !seconds_.count("PlainGrid" + suffix) ||
                !seconds_.count("OctoMapPointCloud" + suffix))
                continue;
            const double ours = seconds_.at("OccupancyMap" + suffix);
            std::printf(
                "%-6s OccupancyMap / PlainGrid (floor) = %5.2fx (target <= 3x);  OctoMap insertPointCloud / "
                "PlainGrid = %5.1fx;  OctoMap / OccupancyMap = %5.1fx\n",
                phase, ours / seconds_.at("PlainGrid" + suffix),
                seconds_.at("OctoMapPointCloud" + suffix) / seconds_.at("PlainGrid" + suffix),
                seconds_.at("OctoMapPointCloud" + suffix) / ours);
        }
    }

private:
    std::map<std::string, double> seconds_;
};

}  // namespace

int main(int argc, char **argv)
{
    benchmark::Initialize(&argc, argv);
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    reporter.printRatios();
    return 0;
}
