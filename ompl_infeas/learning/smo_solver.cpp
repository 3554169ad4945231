#include "ompl_infeas/learning/smo_solver.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "ompl_infeas/core/parallel_for.h"
#include "ompl_infeas/learning/kernel_row_cache.h"

namespace ompl_infeas::learning
{
    namespace
    {
        constexpr double minCurvature = 1e-12;  // for two coincident points of opposite labels
        constexpr std::size_t pollEvery = 256;

        // Optimality in terms of m_t = -y_t G_t: the dual is solved when no pair (i in up, j in
        // low) has m_i > m_j + tolerance. "Up" are the variables that may move with +y_t,
        // "low" those that may move with -y_t.
        bool inUp(signed char y, double a, double C)
        {
            return y > 0 ? a < C : a > 0.0;
        }
        bool inLow(signed char y, double a, double C)
        {
            return y > 0 ? a > 0.0 : a < C;
        }
    }  // namespace

    SmoSolution solveRbfSvm(const Eigen::MatrixXd &points, const std::vector<signed char> &labels,
                            const SmoSettings &settings)
    {
        const auto l = static_cast<std::size_t>(points.rows());
        if (labels.size() != l)
            throw std::invalid_argument("solveRbfSvm: " + std::to_string(labels.size()) + " labels for " +
                                        std::to_string(l) + " points");
        if (l < 2 || points.cols() < 1)
            throw std::invalid_argument("solveRbfSvm: need at least two points of dimension >= 1");
        for (const signed char y : labels)
            if (y != 1 && y != -1)
                throw std::invalid_argument("solveRbfSvm: labels must be +1 or -1");
        if (!(settings.gamma > 0.0) || !(settings.C > 0.0) || !(settings.tolerance > 0.0))
            throw std::invalid_argument("solveRbfSvm: gamma, C and tolerance must be positive");

        const int n = static_cast<int>(points.cols());
        const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = points;
        KernelRowCache kernel(rows.data(), l, n, settings.gamma, settings.cacheMegabytes);
        const double C = settings.C;
        const std::size_t maxIterations =
            settings.maxIterations > 0 ? settings.maxIterations : std::max<std::size_t>(10000000, 100 * l);

        SmoSolution solution;
        solution.alpha = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(l));
        const bool warm = settings.initialAlpha != nullptr && settings.initialAlpha->size() > 0;
        if (warm)
        {
            const Eigen::VectorXd &start = *settings.initialAlpha;
            if (static_cast<std::size_t>(start.size()) != l)
                throw std::invalid_argument("solveRbfSvm: initial alpha has " + std::to_string(start.size()) +
                                            " values for " + std::to_string(l) + " points");
            double balance = 0.0, total = 0.0;
            for (std::size_t t = 0; t < l; ++t)
            {
                const double v = start(static_cast<Eigen::Index>(t));
                if (!(v >= 0.0 && v <= settings.C))
                    throw std::invalid_argument("solveRbfSvm: initial alpha[" + std::to_string(t) + "] = " +
                                                std::to_string(v) + " is outside [0, C]");
                balance += labels[t] * v;
                total += v;
            }
            if (std::abs(balance) > 1e-9 * std::max(1.0, total))
                throw std::invalid_argument("solveRbfSvm: initial alpha has sum y a = " + std::to_string(balance) +
                                            ", expected 0");
            solution.alpha = start;
        }
        double *a = solution.alpha.data();
        std::vector<double> m(l);  // m_t = -y_t G_t with G = Qa - 1; a = 0 gives m_t = y_t
        for (std::size_t t = 0; t < l; ++t)
            m[t] = labels[t];
        // m_t = y_t - sum_s y_s a_s K_st, over the current support, for the rows where stale(t),
        // with the cached rows' float kernel values, on all threads. Rows x support kernel
        // values (tens of millions at 11,000 rows), so the calling thread polls; false when
        // stopped (m is then partly stale and the solve ends stopped).
        auto recomputeM = [&](auto &&stale) {
            std::vector<std::size_t> support;
            for (std::size_t s = 0; s < l; ++s)
                if (a[s] > 0.0)
                    support.push_back(s);
            std::atomic<bool> stop{false};
            parallelFor(l, resolveThreadCount(0), [&](std::size_t begin, std::size_t end, std::size_t slice) {
                for (std::size_t t = begin; t < end && !stop; ++t)
                {
                    if (slice == 0 && (t - begin) % 64 == 0 && settings.shouldStop && settings.shouldStop())
                        stop = true;
                    if (!stale(t))
                        continue;
                    double sum = 0.0;
                    for (const std::size_t s : support)
                        sum += labels[s] * a[s] * static_cast<double>(kernel.value(s, t));
                    m[t] = labels[t] - sum;
                }
            }, 256);
            return !stop;
        };
        if (warm && !recomputeM([](std::size_t) { return true; }))
        {
            solution.stopped = true;
            return solution;
        }

        // Shrinking: variables at a bound that satisfy their optimality condition with a margin
        // leave the active set (most of them, with few support vectors), and their m goes stale;
        // before the solution is accepted it is rebuilt and all of them are checked again.
        std::vector<std::size_t> active(l);
        for (std::size_t t = 0; t < l; ++t)
            active[t] = t;
        const std::size_t shrinkEvery = std::min<std::size_t>(l, 1000);
        std::size_t untilShrink = shrinkEvery;
        std::uint64_t generation = 0;  // changes when the active set grows (cached rows go stale)

        // Returns false when stopped (recomputeM).
        auto rebuildInactive = [&] {
            std::vector<char> isActive(l, 0);
            for (const std::size_t t : active)
                isActive[t] = 1;
            if (!recomputeM([&isActive](std::size_t t) { return isActive[t] == 0; }))
                return false;
            active.resize(l);
            for (std::size_t t = 0; t < l; ++t)
                active[t] = t;
            ++generation;
            return true;
        };

        // Set membership per variable, updated for the two variables that move.
        constexpr unsigned char upBit = 1, lowBit = 2;
        std::vector<unsigned char> sets(l);
        auto membership = [&](std::size_t t) {
            return static_cast<unsigned char>((inUp(labels[t], a[t], C) ? upBit : 0) |
                                              (inLow(labels[t], a[t], C) ? lowBit : 0));
        };
        for (std::size_t t = 0; t < l; ++t)
            sets[t] = membership(t);

        // i is chosen in the same pass that updates m (after the first iteration), saving a pass.
        std::size_t i = l;
        double mUp = -std::numeric_limits<double>::infinity();
        bool chosen = false;
        while (true)
        {
            if (solution.iterations % pollEvery == 0 && settings.shouldStop && settings.shouldStop())
            {
                solution.stopped = true;
                break;
            }
            if (solution.iterations >= maxIterations)
                break;

            if (!chosen)
            {
                // i: the largest m over the up set.
                i = l;
                mUp = -std::numeric_limits<double>::infinity();
                for (const std::size_t t : active)
                    if ((sets[t] & upBit) && m[t] > mUp)
                    {
                        mUp = m[t];
                        i = t;
                    }
            }
            chosen = false;
            // j: over the low set with m_j < m_i, the largest decrease of the objective along
            // the pair, (m_i - m_j)^2 / (2 eta) with eta = K_ii + K_jj - 2 K_ij = 2 - 2 K_ij.
            double mLow = std::numeric_limits<double>::infinity();
            std::size_t j = l;
            if (i < l)
            {
                const float *Ki = kernel.row(i, active, generation);
                double bestGain = 0.0;
                for (const std::size_t t : active)
                {
                    if (!(sets[t] & lowBit))
                        continue;
                    const double mt = m[t];
                    mLow = std::min(mLow, mt);
                    const double gap = mUp - mt;
                    if (gap <= 0.0)
                        continue;
                    const double eta = std::max(2.0 - 2.0 * static_cast<double>(Ki[t]), minCurvature);
                    const double gain = gap * gap / eta;
                    if (gain > bestGain)
                    {
                        bestGain = gain;
                        j = t;
                    }
                }
            }
            if (i == l || j == l || mUp - mLow < settings.tolerance)
            {
                if (active.size() < l)
                {
                    if (!rebuildInactive())
                    {
                        solution.stopped = true;
                        break;
                    }
                    untilShrink = shrinkEvery;
                    continue;  // optimal on the active set: check every variable again
                }
                solution.converged = true;
                break;
            }

            if (--untilShrink == 0)
            {
                untilShrink = shrinkEvery;
                std::size_t kept = 0;
                for (const std::size_t t : active)
                {
                    const bool settled = (sets[t] == upBit && m[t] < mLow) || (sets[t] == lowBit && m[t] > mUp);
                    if (!settled)
                        active[kept++] = t;
                }
                active.resize(kept);
            }

            // Move along a_i += y_i s, a_j -= y_j s (keeps y'a), to the minimum clipped to the box.
            const float *Ki = kernel.row(i, active, generation);
            const float *Kj = kernel.row(j, active, generation);
            const double eta = std::max(2.0 - 2.0 * static_cast<double>(Ki[j]), minCurvature);
            double step = (m[i] - m[j]) / eta;
            const double iRoom = labels[i] > 0 ? C - a[i] : a[i];
            const double jRoom = labels[j] > 0 ? a[j] : C - a[j];
            step = std::min({step, iRoom, jRoom});
            if (!(step > 0.0))
                break;  // both rooms are positive by the set definitions: only NaN input gets here
            a[i] = step == iRoom ? (labels[i] > 0 ? C : 0.0) : std::clamp(a[i] + labels[i] * step, 0.0, C);
            a[j] = step == jRoom ? (labels[j] > 0 ? 0.0 : C) : std::clamp(a[j] - labels[j] * step, 0.0, C);
            sets[i] = membership(i);
            sets[j] = membership(j);
            // G_t changes by y_t s (K_ti - K_tj), so m_t changes by -s (K_ti - K_tj); the next i
            // is the largest new m over the up set.
            i = l;
            mUp = -std::numeric_limits<double>::infinity();
            for (const std::size_t t : active)
            {
                const double mt = m[t] - step * (static_cast<double>(Ki[t]) - static_cast<double>(Kj[t]));
                m[t] = mt;
                if ((sets[t] & upBit) && mt > mUp)
                {
                    mUp = mt;
                    i = t;
                }
            }
            chosen = true;
            ++solution.iterations;
        }
        if (!solution.converged && !solution.stopped && active.size() < l && !rebuildInactive())
            solution.stopped = true;

        // Bias: m_t for every free variable at the optimum; their mean is the stable estimate.
        // With none free, any value between the bounds the two sets give is optimal.
        double freeSum = 0.0;
        std::size_t freeCount = 0;
        double upMax = -std::numeric_limits<double>::infinity(), lowMin = std::numeric_limits<double>::infinity();
        for (std::size_t t = 0; t < l; ++t)
        {
            if (a[t] > 0.0 && a[t] < C)
            {
                freeSum += m[t];
                ++freeCount;
            }
            if (inUp(labels[t], a[t], C))
                upMax = std::max(upMax, m[t]);
            if (inLow(labels[t], a[t], C))
                lowMin = std::min(lowMin, m[t]);
        }
        if (freeCount > 0)
            solution.bias = freeSum / static_cast<double>(freeCount);
        else if (std::isfinite(upMax) && std::isfinite(lowMin))
            solution.bias = 0.5 * (upMax + lowMin);
        else
            solution.bias = std::isfinite(upMax) ? upMax : (std::isfinite(lowMin) ? lowMin : 0.0);
        return solution;
    }
}  // namespace ompl_infeas::learning
