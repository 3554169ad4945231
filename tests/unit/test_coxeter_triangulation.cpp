// The lattice map and point location against GUDHI's Coxeter_triangulation.
#include <cmath>
#include <random>

#include <catch2/catch_template_test_macros.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include "coxeter_test_support.h"
#include "ompl_infeas/coxeter/coxeter_triangulation.h"
#include "ompl_infeas/coxeter/dimension_dispatch.h"

using namespace coxeter_test;
using Catch::Matchers::ContainsSubstring;

#define OMPL_INFEAS_GUDHI_DIMENSIONS                                                                          \
    (std::integral_constant<int, 2>), (std::integral_constant<int, 3>), (std::integral_constant<int, 4>), \
        (std::integral_constant<int, 5>), (std::integral_constant<int, 6>)

namespace
{
    Gudhi::coxeter_triangulation::Coxeter_triangulation<> gudhiTriangulation(int n, double lambda,
                                                                             const Eigen::VectorXd &offset)
    {
        Gudhi::coxeter_triangulation::Coxeter_triangulation<> cox(static_cast<std::size_t>(n));
        cox.change_matrix(lambda * cox.matrix());
        cox.change_offset(offset);
        return cox;
    }
}  // namespace

TEMPLATE_TEST_CASE("our A~n construction is GUDHI's matrix", "[coxeter][gudhi]", OMPL_INFEAS_GUDHI_DIMENSIONS)
{
    constexpr int N = TestType::value;
    const Eigen::VectorXd offset = Eigen::VectorXd::LinSpaced(N, 0.1, 0.3);
    const auto ours = CoxeterTriangulation::coxeter(N, 0.37, offset);
    const auto theirs = gudhiTriangulation(N, 0.37, offset);
    CHECK((ours.matrix() - theirs.matrix()).cwiseAbs().maxCoeff() <= 1e-15);
    CHECK(ours.offset() == theirs.offset());
}

TEMPLATE_TEST_CASE("locate and Cartesian coordinates agree with GUDHI", "[coxeter][gudhi]", OMPL_INFEAS_GUDHI_DIMENSIONS)
{
    constexpr int N = TestType::value;
    std::mt19937 rng(5000 + N);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (double lambda : {0.05, 0.3, 1.7})
    {
        Eigen::VectorXd offset(N);
        for (int i = 0; i < N; ++i)
            offset(i) = unit(rng);
        const auto theirs = gudhiTriangulation(N, lambda, offset);
        // Inject GUDHI's own matrix, as the tracer tests do, so both use the same numbers.
        const CoxeterTriangulation ours(theirs.matrix(), theirs.offset());
        const LatticeMap<N> map = ours.latticeMap<N>();
        for (int trial = 0; trial < 500; ++trial)
        {
            Eigen::VectorXd p(N);
            for (int i = 0; i < N; ++i)
                p(i) = 3.0 * unit(rng);
            Simplex<N> located{};
            REQUIRE(locate<N>(map, p.data(), located));
            const Simplex<N> expected = fromGudhi<N>(theirs.locate_point(p));
            REQUIRE(flat<N>(located) == flat<N>(expected));
            for (int j = 0; j <= located.dim; ++j)
            {
                const Vertex<N> v = vertexOf<N>(located, j);
                double x[N];
                cartesian<N>(map, v, x);
                const Eigen::VectorXd g = theirs.cartesian_coordinates(std::vector<int>(v.c, v.c + N));
                for (int i = 0; i < N; ++i)
                    CHECK(std::abs(x[i] - g(i)) <= 1e-12);
            }
        }
    }
}

TEST_CASE("a point on a face locates to the smallest simplex holding it", "[coxeter]")
{
    // With the identity map the lattice coordinates are exact, so ties are exact too.
    const CoxeterTriangulation identity(Eigen::MatrixXd::Identity(3, 3), Eigen::VectorXd::Zero(3));
    const LatticeMap<3> map = identity.latticeMap<3>();
    Simplex<3> s{};
    const double onTriangle[3] = {1.5, 2.5, 3.25};  // z = (.5, .5, .25, 0): parts {0,1}, {2}, {3}
    REQUIRE(locate<3>(map, onTriangle, s));
    CHECK(s.dim == 2);
    CHECK(s.base == Vertex<3>{{1, 2, 3}});
    CHECK(s.parts[0] == 0b0011);
    CHECK(s.parts[1] == 0b0100);
    CHECK(s.parts[2] == 0b1000);
    const double onVertex[3] = {-2.0, 0.0, 5.0};
    REQUIRE(locate<3>(map, onVertex, s));
    CHECK(s.dim == 0);
    CHECK(s.base == Vertex<3>{{-2, 0, 5}});
    const double tooFar[3] = {0.0, 3e9, 0.0};
    CHECK_FALSE(locate<3>(map, tooFar, s));
    const double notANumber[3] = {0.0, std::nan(""), 0.0};
    CHECK_FALSE(locate<3>(map, notANumber, s));
}

TEST_CASE("a refined triangulation has every coarse vertex as a fine vertex", "[coxeter]")
{
    const auto coarse = CoxeterTriangulation::coxeter(4, 0.8, Eigen::VectorXd::Constant(4, 0.01));
    const auto fine = coarse.refined(3);
    const LatticeMap<4> c = coarse.latticeMap<4>(), f = fine.latticeMap<4>();
    const Vertex<4> v{{2, -1, 0, 5}};
    const Vertex<4> v3{{6, -3, 0, 15}};
    double xc[4], xf[4];
    cartesian<4>(c, v, xc);
    cartesian<4>(f, v3, xf);
    for (int i = 0; i < 4; ++i)
        CHECK(std::abs(xc[i] - xf[i]) <= 1e-12);
}

TEST_CASE("bad triangulation input gets an error naming the field", "[coxeter]")
{
    CHECK_THROWS_WITH(CoxeterTriangulation::coxeter(9, 1.0, Eigen::VectorXd::Zero(9)), ContainsSubstring("dimension is 9"));
    CHECK_THROWS_WITH(CoxeterTriangulation::coxeter(3, -1.0, Eigen::VectorXd::Zero(3)), ContainsSubstring("lambda"));
    CHECK_THROWS_WITH(CoxeterTriangulation::coxeter(3, 1.0, Eigen::VectorXd::Zero(2)), ContainsSubstring("offset has 2"));
    CHECK_THROWS_WITH(CoxeterTriangulation(Eigen::MatrixXd::Zero(3, 3), Eigen::VectorXd::Zero(3)),
                      ContainsSubstring("singular"));
    CHECK_THROWS_WITH(CoxeterTriangulation(Eigen::MatrixXd::Identity(3, 2), Eigen::VectorXd::Zero(3)),
                      ContainsSubstring("square"));
    const auto t = CoxeterTriangulation::coxeter(3, 1.0, Eigen::VectorXd::Zero(3));
    CHECK_THROWS_WITH(t.latticeMap<4>(), ContainsSubstring("dimension 3"));
    CHECK_THROWS_WITH(t.refined(0), ContainsSubstring("k is 0"));
    CHECK_THROWS_WITH(dispatchDimension(1, [](auto) { return 0; }), ContainsSubstring("dimension 1"));
    CHECK(dispatchDimension(5, [](auto n) { return decltype(n)::value; }) == 5);
}
