#include "nbv/common/MinimumCostAssignment.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace nbv
{
namespace
{
/// Checks the matrix and returns a finite cost that outweighs any sum of finite ones, for the forbidden pairs.
double forbiddenCost(const std::vector<std::vector<double>> &cost)
{
    double finite_sum = 0.0;
    for (const std::vector<double> &row : cost)
    {
        if (row.size() != cost.front().size())
            throw std::invalid_argument("minimumCostAssignment: the rows have different lengths");
        for (const double value : row)
        {
            if (std::isnan(value) || value < 0.0)
                throw std::invalid_argument("minimumCostAssignment: a cost is NaN or negative");
            if (std::isfinite(value))
                finite_sum += value;
        }
    }
    return 1.0 + 2.0 * finite_sum;
}

/// The Hungarian method for rows <= columns, on finite costs: per row its column.
std::vector<int> assignRowsToColumns(const std::vector<std::vector<double>> &cost)
{
    // 1-based potentials u (rows) and v (columns); column_row[j] is the row matched to column j, 0 for none, and
    // column 0 stands for the row being added.
    const std::size_t rows = cost.size(), columns = cost.front().size();
    const double infinity = std::numeric_limits<double>::infinity();
    std::vector<double> u(rows + 1, 0.0), v(columns + 1, 0.0);
    std::vector<std::size_t> column_row(columns + 1, 0), previous(columns + 1, 0);
    for (std::size_t row = 1; row <= rows; ++row)
    {
        column_row[0] = row;
        std::size_t column = 0;
        std::vector<double> slack(columns + 1, infinity);
        std::vector<bool> used(columns + 1, false);
        do  // grow the alternating tree until it reaches a free column
        {
            used[column] = true;
            const std::size_t tree_row = column_row[column];
            double delta = infinity;
            std::size_t next = 0;
            for (std::size_t j = 1; j <= columns; ++j)
                if (!used[j])
                {
                    const double reduced = cost[tree_row - 1][j - 1] - u[tree_row] - v[j];
                    if (reduced < slack[j])
                    {
                        slack[j] = reduced;
                        previous[j] = column;
                    }
                    if (slack[j] < delta)
                    {
                        delta = slack[j];
                        next = j;
                    }
                }
            for (std::size_t j = 0; j <= columns; ++j)
                if (used[j])
                {
                    u[column_row[j]] += delta;
                    v[j] -= delta;
                }
                else
                    slack[j] -= delta;
            column = next;
        } while (column_row[column] != 0);
        do  // flip the augmenting path
        {
            const std::size_t before = previous[column];
            column_row[column] = column_row[before];
            column = before;
        } while (column != 0);
    }
    std::vector<int> assigned(rows, -1);
    for (std::size_t j = 1; j <= columns; ++j)
        if (column_row[j] != 0)
            assigned[column_row[j] - 1] = static_cast<int>(j - 1);
    return assigned;
}

}  // namespace

std::vector<int> minimumCostAssignment(const std::vector<std::vector<double>> &cost)
{
    if (cost.empty() || cost.front().empty())
        return std::vector<int>(cost.size(), -1);
    const double forbidden = forbiddenCost(cost);
    const std::size_t rows = cost.size(), columns = cost.front().size();
    const bool transpose = rows > columns;  // the method adds rows one by one and needs a free column for each
    std::vector<std::vector<double>> finite(transpose ? columns : rows,
                                            std::vector<double>(transpose ? rows : columns));
    for (std::size_t i = 0; i < rows; ++i)
        for (std::size_t j = 0; j < columns; ++j)
        {
            const double value = std::isfinite(cost[i][j]) ? cost[i][j] : forbidden;
            (transpose ? finite[j][i] : finite[i][j]) = value;
        }
    const std::vector<int> solved = assignRowsToColumns(finite);
    std::vector<int> assigned(rows, -1);
    for (std::size_t k = 0; k < solved.size(); ++k)
    {
        if (solved[k] < 0)
            continue;
        const std::size_t row = transpose ? static_cast<std::size_t>(solved[k]) : k;
        const std::size_t column = transpose ? k : static_cast<std::size_t>(solved[k]);
        if (std::isfinite(cost[row][column]))
            assigned[row] = static_cast<int>(column);
    }
    return assigned;
}

}  // namespace nbv
