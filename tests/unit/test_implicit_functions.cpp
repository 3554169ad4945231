#include <cmath>
#include <random>
#include <string>

#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include "ompl_infeas/manifold/implicit_function.h"

using namespace ompl_infeas::manifold;
using Catch::Matchers::ContainsSubstring;

namespace
{
    // Analytic gradients against central differences at random points.
    void checkGradients(const ImplicitFunction &f, unsigned seed)
    {
        const int n = f.dimension();
        std::mt19937 rng(seed);
        std::normal_distribution<double> normal(0.0, 0.7);
        const std::size_t count = 50;
        std::vector<double> points(count * n), values(count), gradients(count * n), plain(count);
        for (double &p : points)
            p = normal(rng);
        f.valuesAndGradients(points.data(), count, values.data(), gradients.data());
        f.values(points.data(), count, plain.data());
        CHECK(values == plain);
        const double h = 1e-6;
        for (std::size_t k = 0; k < count; ++k)
            for (int i = 0; i < n; ++i)
            {
                std::vector<double> a(points.begin() + k * n, points.begin() + (k + 1) * n), b = a;
                a[i] += h;
                b[i] -= h;
                double fa = 0.0, fb = 0.0;
                f.values(a.data(), 1, &fa);
                f.values(b.data(), 1, &fb);
                CHECK(std::abs((fa - fb) / (2 * h) - gradients[k * n + i]) < 1e-6 * (1 + std::abs(gradients[k * n + i])));
            }
    }
}  // namespace

TEST_CASE("sphere and RBF values and gradients", "[manifold]")
{
    const SphereFunction sphere(Eigen::Vector3d(0.1, -0.2, 0.3), 0.5);
    CHECK(sphere.value(Eigen::Vector3d(0.1, -0.2, 0.8)) == 0.0);
    CHECK(sphere.value(Eigen::Vector3d(0.1, -0.2, 0.3)) == -0.25);
    checkGradients(sphere, 1);

    Eigen::MatrixXd x(3, 4);
    x << 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0;
    const RbfFunction rbf(x, Eigen::Vector3d(1.0, -0.5, 0.25), 2.0, -0.1);
    CHECK(rbf.supportVectorCount() == 3);
    // At x_0: 1 + (-0.5) e^{-2} + 0.25 e^{-4} - 0.1.
    CHECK(std::abs(rbf.value(Eigen::Vector4d::Zero()) - (1.0 - 0.5 * std::exp(-2.0) + 0.25 * std::exp(-4.0) - 0.1)) <
          1e-15);
    checkGradients(rbf, 2);
}

TEST_CASE("implicit functions reject malformed parameters", "[manifold]")
{
    CHECK_THROWS_WITH(SphereFunction(Eigen::Vector2d(0, 0), -1.0), ContainsSubstring("radius"));
    CHECK_THROWS_WITH(RbfFunction(Eigen::MatrixXd::Zero(3, 2), Eigen::VectorXd::Zero(2), 1.0, 0.0),
                      ContainsSubstring("coefficients has 2 entries; expected one per support vector (3)"));
    CHECK_THROWS_WITH(RbfFunction(Eigen::MatrixXd::Zero(3, 2), Eigen::VectorXd::Zero(3), 0.0, 0.0),
                      ContainsSubstring("gamma"));
    const SphereFunction sphere(Eigen::Vector2d(0, 0), 1.0);
    CHECK_THROWS_WITH(sphere.value(Eigen::Vector3d(0, 0, 0)), ContainsSubstring("expected 2"));
}

TEST_CASE("Wendland patches are bumps of compact support: beyond it the function is exactly unchanged", "[manifold]")
{
    Eigen::MatrixXd x(2, 3);
    x << 0.2, 0.3, 0.4, 0.7, 0.6, 0.5;
    const RbfFunction learned(x, Eigen::Vector2d(1.0, -0.8), 1.5, 0.1);
    Eigen::MatrixXd centres(2, 3);
    centres << 0.5, 0.5, 0.5, 0.1, 0.9, 0.2;
    const double patchGamma = 25.0;  // support radius 0.2
    const RbfFunction patched =
        learned.withPatches(centres, Eigen::Vector2d(0.3, -0.2), patchGamma, PatchShape::Wendland);
    CHECK(patched.patchShape() == PatchShape::Wendland);
    CHECK(learned.patchShape() == PatchShape::Gaussian);
    // In 3 dimensions the exponent is l = 3: phi(t) = (1 - t)^4 (4 t + 1).
    const Eigen::Vector3d q(0.45, 0.52, 0.47);
    const double t = std::sqrt(patchGamma * (q - Eigen::Vector3d(0.5, 0.5, 0.5)).squaredNorm());
    const double phi = std::pow(1.0 - t, 4) * (4.0 * t + 1.0);
    CHECK(std::abs(patched.value(q) - (learned.value(q) + 0.3 * phi)) < 1e-15);
    CHECK(patched.value(Eigen::Vector3d(0.5, 0.5, 0.5)) == learned.value(Eigen::Vector3d(0.5, 0.5, 0.5)) + 0.3);
    // Just beyond both radii the value is the learned function's, bit for bit.
    for (const Eigen::Vector3d &far : {Eigen::Vector3d(0.71, 0.5, 0.5), Eigen::Vector3d(0.5, 0.5, 0.29),
                                       Eigen::Vector3d(0.9, 0.1, 0.9), Eigen::Vector3d(0.1, 0.9, 0.41)})
        CHECK(patched.value(far) == learned.value(far));
    // Gradients by central differences, at points inside the first bump's support.
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> near(-0.11, 0.11);
    for (int k = 0; k < 40; ++k)
    {
        const Eigen::Vector3d p = Eigen::Vector3d(0.5, 0.5, 0.5) + Eigen::Vector3d(near(rng), near(rng), near(rng));
        double value = 0.0, gradient[3];
        patched.valuesAndGradients(p.data(), 1, &value, gradient);
        CHECK(value == patched.value(p));
        for (int i = 0; i < 3; ++i)
        {
            Eigen::Vector3d a = p, b = p;
            a(i) += 1e-6;
            b(i) -= 1e-6;
            CHECK(std::abs((patched.value(a) - patched.value(b)) / 2e-6 - gradient[i]) < 1e-6 * (1 + std::abs(gradient[i])));
        }
    }
    // The bump's gradient goes to 0 at its support's edge: inside it, the learned gradient.
    const Eigen::Vector3d edge(0.5 + 0.2 - 1e-9, 0.5, 0.5);
    double value = 0.0, g[3], l[3];
    patched.valuesAndGradients(edge.data(), 1, &value, g);
    learned.valuesAndGradients(edge.data(), 1, &value, l);
    for (int i = 0; i < 3; ++i)
        CHECK(std::abs(g[i] - l[i]) < 1e-12);
    CHECK_THROWS_WITH(patched.withPatches(centres, Eigen::Vector2d(0.1, 0.1), patchGamma, PatchShape::Gaussian),
                      ContainsSubstring("shape differs"));
    CHECK_THROWS_WITH(learned.withPatches(centres, Eigen::Vector2d(0.1, 0.1), patchGamma, static_cast<PatchShape>(7)),
                      ContainsSubstring("neither Gaussian (0) nor Wendland (1)"));
    // The names parameters, options and proof files use, both ways.
    for (const PatchShape shape : {PatchShape::Gaussian, PatchShape::Wendland})
        CHECK(patchShapeNamed(patchShapeName(shape)) == shape);
    CHECK(std::string(patchShapeName(PatchShape::Wendland)) == "wendland");
    CHECK(patchShapeName(static_cast<PatchShape>(7)) == nullptr);
    CHECK_FALSE(patchShapeNamed("Wendland").has_value());
}

TEST_CASE("patches add narrow bumps of their own width; the function without them is unchanged", "[manifold]")
{
    Eigen::MatrixXd x(2, 2);
    x << 0.2, 0.3, 0.7, 0.6;
    const RbfFunction learned(x, Eigen::Vector2d(1.0, -0.8), 1.5, 0.1);
    Eigen::MatrixXd centres(2, 2);
    centres << 0.5, 0.5, 0.1, 0.9;
    const RbfFunction patched = learned.withPatches(centres, Eigen::Vector2d(0.3, -0.2), 40.0);
    CHECK(patched.supportVectorCount() == 2);
    CHECK(patched.patchCount() == 2);
    CHECK(patched.patchGamma() == 40.0);
    CHECK(patched.patchCentres() == centres);
    CHECK(patched.patchCoefficients() == Eigen::Vector2d(0.3, -0.2));
    CHECK(learned.patchCount() == 0);
    const Eigen::Vector2d q(0.45, 0.52);
    const double bumps = 0.3 * std::exp(-40.0 * (q - Eigen::Vector2d(0.5, 0.5)).squaredNorm()) -
                         0.2 * std::exp(-40.0 * (q - Eigen::Vector2d(0.1, 0.9)).squaredNorm());
    CHECK(std::abs(patched.value(q) - (learned.value(q) + bumps)) < 1e-15);
    checkGradients(patched, 2);

    // More patches go after the first; a new bias keeps them.
    Eigen::MatrixXd more(1, 2);
    more << 0.9, 0.1;
    const RbfFunction twice = patched.withPatches(more, Eigen::VectorXd::Constant(1, 0.05), 40.0).withBias(-0.3);
    CHECK(twice.patchCount() == 3);
    CHECK(twice.bias() == -0.3);
    CHECK(std::abs(twice.value(q) - (patched.value(q) - 0.4 +
                                     0.05 * std::exp(-40.0 * (q - Eigen::Vector2d(0.9, 0.1)).squaredNorm()))) < 1e-15);

    CHECK_THROWS_WITH(learned.withPatches(Eigen::MatrixXd::Zero(1, 3), Eigen::VectorXd::Zero(1), 40.0),
                      ContainsSubstring("expected the dimension, 2"));
    CHECK_THROWS_WITH(learned.withPatches(centres, Eigen::VectorXd::Zero(3), 40.0),
                      ContainsSubstring("patch coefficients has 3 entries"));
    CHECK_THROWS_WITH(learned.withPatches(centres, Eigen::Vector2d(0.3, -0.2), 0.0), ContainsSubstring("patchGamma"));
    CHECK_THROWS_WITH(patched.withPatches(more, Eigen::VectorXd::Constant(1, 0.05), 20.0),
                      ContainsSubstring("differs"));
}
