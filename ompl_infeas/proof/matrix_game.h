#ifndef OMPL_INFEAS_PROOF_MATRIX_GAME_H
#define OMPL_INFEAS_PROOF_MATRIX_GAME_H

/// \file
/// \brief The maximin mixed strategy of a small matrix game, for certifying a facet piece by
/// several witness pairs at once (docs/soundness.md, step 7).
///
/// Rows are the piece's vertices, columns the candidate pairs, a[v][p] a lower bound on pair p's
/// penetration at vertex v. The column player looks for weights l (l >= 0, sum 1) with
/// min_v sum_p l_p a[v][p] as large as possible. The solver only proposes the weights: the
/// caller evaluates that minimum itself, so a rounding error here can cost a certificate but
/// never make a wrong one. Fixed-size arrays, no heap: the sizes are template parameters. Shared
/// by the CPU and the CUDA kernel of facet certification (OMPL_INFEAS_HD, no standard library).

#include <cmath>

#include "ompl_infeas/core/host_device.h"

namespace ompl_infeas::proof
{
    namespace detail
    {
        /// The standard minimum and maximum as device code can have them (the same choice of
        /// two equal values).
        OMPL_INFEAS_HD inline double smaller(double a, double b)
        {
            return b < a ? b : a;
        }
        OMPL_INFEAS_HD inline double larger(double a, double b)
        {
            return a < b ? b : a;
        }
    }  // namespace detail

    /// \brief What the weights guarantee: min over the rows of the weighted row sums of the
    /// rows x cols game a (row-major). This, evaluated by the caller, is the certificate.
    OMPL_INFEAS_HD inline double guaranteedValue(const double *a, int rows, int cols, const double *weights)
    {
        double value = HUGE_VAL;
        for (int v = 0; v < rows; ++v)
        {
            double s = 0.0;
            for (int p = 0; p < cols; ++p)
                s += a[v * cols + p] * weights[p];
            value = detail::smaller(value, s);
        }
        return value;
    }

    /// \brief Maximin weights of the rows x cols game a (row-major, a[v * cols + p]): writes them
    /// to weights (cols entries, >= 0, summing to 1) and returns the game's value as the solver
    /// found it (guaranteedValue with those weights). MaxRows and MaxCols bound rows and cols.
    ///
    /// Method: shift a so every entry is positive (the value shifts by the same amount), then
    /// the classic reduction: the column player's strategy is y / sum y for the y that
    /// minimises sum y subject to a y >= 1, y >= 0. That is the dual of max sum z subject to
    /// a^T z <= 1, z >= 0, whose origin is feasible, so one phase of the tableau simplex (Bland's
    /// rule, which cannot cycle) solves it, and y is read off the slacks' reduced costs.
    template <int MaxRows, int MaxCols>
    OMPL_INFEAS_HD inline double maximinWeights(const double *a, int rows, int cols, double *weights)
    {
        if (cols == 1 || rows == 0)
        {
            for (int p = 0; p < cols; ++p)
                weights[p] = 1.0 / cols;
            return guaranteedValue(a, rows, cols, weights);
        }
        double lowest = HUGE_VAL, highest = -HUGE_VAL;
        for (int i = 0; i < rows * cols; ++i)
        {
            lowest = detail::smaller(lowest, a[i]);
            highest = detail::larger(highest, a[i]);
        }
        // Positive entries, scaled near 1 so the pivots' tolerances mean the same for any units.
        const double scale = detail::larger(highest - lowest, 1e-300);
        const double shift = 1.0 - lowest / scale;  // entry / scale + shift lies in [1, 2]
        // Tableau: cols constraint rows (sum_v a[v][p] z_v + s_p = 1), then the objective row.
        // Columns: z_0..z_{rows-1}, s_0..s_{cols-1}, right-hand side.
        constexpr int Width = MaxRows + MaxCols + 1;
        const int width = rows + cols + 1, rhs = rows + cols;
        double t[MaxCols + 1][Width];
        int basis[MaxCols];
        for (int p = 0; p < cols; ++p)
        {
            for (int v = 0; v < rows; ++v)
                t[p][v] = a[v * cols + p] / scale + shift;
            for (int q = 0; q < cols; ++q)
                t[p][rows + q] = p == q ? 1.0 : 0.0;
            t[p][rhs] = 1.0;
            basis[p] = rows + p;
        }
        for (int j = 0; j < width; ++j)
            t[cols][j] = j < rows ? -1.0 : 0.0;  // maximise sum z: reduced costs -1
        constexpr double eps = 1e-12;
        for (int iteration = 0; iteration < 50 * (MaxRows + MaxCols); ++iteration)
        {
            int enter = -1;
            for (int j = 0; j < rows + cols && enter < 0; ++j)
                if (t[cols][j] < -eps)
                    enter = j;  // Bland: the lowest index that improves
            if (enter < 0)
                break;
            int leave = -1;
            double best = HUGE_VAL;
            for (int p = 0; p < cols; ++p)
                if (t[p][enter] > eps)
                {
                    const double ratio = t[p][rhs] / t[p][enter];
                    if (ratio < best - eps || (ratio <= best + eps && leave >= 0 && basis[p] < basis[leave]))
                    {
                        best = ratio;
                        leave = p;
                    }
                }
            if (leave < 0)
                break;  // unbounded: cannot happen with positive entries; keep what we have
            const double pivot = t[leave][enter];
            for (int j = 0; j < width; ++j)
                t[leave][j] /= pivot;
            for (int p = 0; p <= cols; ++p)
                if (p != leave && t[p][enter] != 0.0)
                {
                    const double factor = t[p][enter];
                    for (int j = 0; j < width; ++j)
                        t[p][j] -= factor * t[leave][j];
                }
            basis[leave] = enter;
        }
        // The dual's y_p is slack p's reduced cost; sum y = sum z = 1 / value.
        double total = 0.0;
        for (int p = 0; p < cols; ++p)
        {
            weights[p] = detail::larger(0.0, t[cols][rows + p]);
            total += weights[p];
        }
        if (!(total > 0.0))
        {
            for (int p = 0; p < cols; ++p)
                weights[p] = 1.0 / cols;
            total = 1.0;
        }
        for (int p = 0; p < cols; ++p)
            weights[p] /= total;
        return guaranteedValue(a, rows, cols, weights);
    }
}  // namespace ompl_infeas::proof

#endif
