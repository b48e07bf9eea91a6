#include <gtest/gtest.h>

#include <random>
#include <set>

#include "TestMaps.hpp"
#include "nbv/exploration/FrontierClusters.hpp"

using nbv::CellState;
using nbv::Index;

namespace
{
std::set<std::pair<int, int>> cellsOf(const std::vector<nbv::FrontierCluster> &clusters)
{
    std::set<std::pair<int, int>> cells;
    for (const nbv::FrontierCluster &cluster : clusters)
        for (const Index &cell : cluster.cells)
            EXPECT_TRUE(cells.insert({cell.x(), cell.y()}).second) << "a cell in two clusters";
    return cells;
}

std::set<std::pair<int, int>> frontierOf(const nbv::OccupancyMap &map)
{
    std::set<std::pair<int, int>> cells;
    for (const Index &cell : map.frontierCells())
        cells.insert({cell.x(), cell.y()});
    return cells;
}

void expectExtentsAtMost(const std::vector<nbv::FrontierCluster> &clusters, int cells)
{
    for (const nbv::FrontierCluster &cluster : clusters)
    {
        Index low = cluster.cells.front(), high = cluster.cells.front();
        for (const Index &cell : cluster.cells)
        {
            low = low.cwiseMin(cell);
            high = high.cwiseMax(cell);
        }
        EXPECT_LE((high - low).maxCoeff() + 1, cells);
    }
}

}  // namespace

TEST(FrontierClusters, CutsALongFrontierIntoPiecesThatCoverItOnce)
{
    // 1 m cells: a free strip 10 m long with unknown above it, a 10-cell frontier cut into clusters of at most 3 m.
    const nbv::OccupancyMap map = nbv_test::mapFromRows(
        {
            "??????????",
            "..........",
            "##########",
        },
        1.0);
    nbv::FrontierClusters clusters(3.0);
    EXPECT_TRUE(clusters.update(map));
    EXPECT_GE(clusters.clusters().size(), 4u);
    EXPECT_EQ(cellsOf(clusters.clusters()), frontierOf(map));
    expectExtentsAtMost(clusters.clusters(), 3);
    EXPECT_FALSE(clusters.update(map));  // nothing changed
}

TEST(FrontierClustersIncremental, StaysTheMapsFrontierThroughRandomChangesAndKeepsDistantIds)
{
    nbv::OccupancyMap map(nbv::GridGeometry(nbv::Position(0, 0), 0.05, 200, 120));
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> x(0, 199), y(0, 119), state(0, 2);
    // Free rooms first, then changes scattered over the map.
    for (int i = 0; i < 30; ++i)
    {
        const Index corner(x(rng), y(rng));
        for (int dy = 0; dy < 15; ++dy)
            for (int dx = 0; dx < 15; ++dx)
                if (map.geometry().contains(corner + Index(dx, dy)))
                    map.setCellState(corner + Index(dx, dy), CellState::Free);
    }
    nbv::FrontierClusters clusters(0.5);
    clusters.update(map);
    // A far corner, left alone below, keeps its clusters' ids.
    std::set<std::uint32_t> far_ids;
    for (const nbv::FrontierCluster &cluster : clusters.clusters())
        if (cluster.middle_m.x() > 7.0 && cluster.middle_m.y() > 4.0)
            far_ids.insert(cluster.id);
    for (int round = 0; round < 20; ++round)
    {
        for (int i = 0; i < 40; ++i)
        {
            const Index cell(x(rng) % 120, y(rng) % 70);  // inside x < 6 m, y < 3.5 m
            map.setCellState(cell, static_cast<CellState>(state(rng)));
        }
        clusters.update(map);
        ASSERT_EQ(cellsOf(clusters.clusters()), frontierOf(map)) << "round " << round;
        expectExtentsAtMost(clusters.clusters(), 10);
    }
    std::set<std::uint32_t> ids;
    for (const nbv::FrontierCluster &cluster : clusters.clusters())
        ids.insert(cluster.id);
    for (const std::uint32_t id : far_ids)
        EXPECT_EQ(ids.count(id), 1u) << "cluster " << id << " lay far from every change";
}

TEST(FrontierClusters, UnknownAreaBeyondAWallStripIsSmallBeyondOpenSpaceLarge)
{
    // 0.1 m cells. Top: open unknown space above a frontier. Bottom: one row of unknown wall cells between a
    // free row and the occupied rest of the wall.
    std::vector<std::string> rows = nbv_test::filledRows(40, 20, '?');
    for (int r = 10; r < 14; ++r)
        rows[r] = std::string(40, '.');
    rows[14] = std::string(40, '?');
    rows[15] = std::string(40, '.');
    for (int r = 16; r < 20; ++r)
        rows[r] = std::string(40, '#');
    const nbv::OccupancyMap map = nbv_test::mapFromRows(rows, 0.1);
    nbv::FrontierClusters clusters(1.0);
    clusters.update(map);
    double open = 0.0, strip = 1e9;
    for (const nbv::FrontierCluster &cluster : clusters.clusters())
    {
        const double area = nbv::unknownAreaBeyond(map, cluster, 1.0);
        // Cell rows from the top: the open frontier lies at y = 0.95 m (row 10), the strip at y = 0.55 m.
        if (cluster.middle_m.y() > 0.9)
            open = std::max(open, area);
        else
            strip = std::min(strip, area);
    }
    EXPECT_GT(open, 1.0);   // a half disk of 1 m, clipped by the map's edge at most
    EXPECT_LT(strip, 0.3);  // one row of 0.1 m cells, 2 m long at most
}
