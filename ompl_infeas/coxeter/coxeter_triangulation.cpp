#include "ompl_infeas/coxeter/coxeter_triangulation.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include "ompl_infeas/coxeter/simplex.h"

namespace ompl_infeas::coxeter
{
    namespace
    {
        void checkDimension(long n, const char *what)
        {
            if (n < kMinDimension || n > kMaxDimension)
                throw std::invalid_argument(std::string("CoxeterTriangulation: ") + what + " is " + std::to_string(n) +
                                            "; expected " + std::to_string(kMinDimension) + " to " +
                                            std::to_string(kMaxDimension));
        }

        // GUDHI's root matrix: (L V D^{1/2})^{-1}, with cartan = V D V^T the Cartan matrix of A_n
        // (1 on the diagonal, -1/2 beside it) and L the lower-triangular matrix of ones.
        Eigen::MatrixXd rootMatrix(int n)
        {
            Eigen::MatrixXd cartan = Eigen::MatrixXd::Identity(n, n);
            for (int i = 1; i < n; ++i)
            {
                cartan(i - 1, i) = -0.5;
                cartan(i, i - 1) = -0.5;
            }
            const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(cartan);
            Eigen::VectorXd sqrtDiagonal(n);
            for (int i = 0; i < n; ++i)
                sqrtDiagonal(i) = std::sqrt(eigen.eigenvalues()[i]);
            const Eigen::MatrixXd lower = Eigen::MatrixXd::Ones(n, n).triangularView<Eigen::Lower>();
            return (lower * eigen.eigenvectors() * sqrtDiagonal.asDiagonal()).inverse();
        }
    }  // namespace

    CoxeterTriangulation CoxeterTriangulation::coxeter(int dimension, double lambda, const Eigen::VectorXd &offset)
    {
        checkDimension(dimension, "dimension");
        if (!(lambda > 0.0) || !std::isfinite(lambda))
            throw std::invalid_argument("CoxeterTriangulation: lambda is " + std::to_string(lambda) +
                                        "; expected a finite positive simplex size");
        return CoxeterTriangulation(lambda * rootMatrix(dimension), offset);
    }

    CoxeterTriangulation::CoxeterTriangulation(const Eigen::MatrixXd &matrix, const Eigen::VectorXd &offset)
      : matrix_(matrix), offset_(offset)
    {
        checkDimension(matrix.rows(), "matrix row count");
        if (matrix.cols() != matrix.rows())
            throw std::invalid_argument("CoxeterTriangulation: matrix is " + std::to_string(matrix.rows()) + "x" +
                                        std::to_string(matrix.cols()) + "; expected a square matrix");
        if (offset.size() != matrix.rows())
            throw std::invalid_argument("CoxeterTriangulation: offset has " + std::to_string(offset.size()) +
                                        " entries; expected " + std::to_string(matrix.rows()));
        if (!matrix.allFinite() || !offset.allFinite())
            throw std::invalid_argument("CoxeterTriangulation: matrix and offset must be finite");
        const Eigen::JacobiSVD<Eigen::MatrixXd> svd(matrix);
        const double largest = svd.singularValues()(0);
        const double smallest = svd.singularValues()(matrix.rows() - 1);
        if (!(smallest > 1e-12 * largest))
            throw std::invalid_argument("CoxeterTriangulation: matrix is singular or nearly so (condition number " +
                                        std::to_string(largest / smallest) + "); expected an invertible matrix");
        inverse_ = matrix.inverse();
    }

    CoxeterTriangulation CoxeterTriangulation::refined(int k) const
    {
        if (k < 1)
            throw std::invalid_argument("CoxeterTriangulation::refined: k is " + std::to_string(k) +
                                        "; expected a positive integer");
        return CoxeterTriangulation(matrix_ / static_cast<double>(k), offset_);
    }

    template <int N>
    LatticeMap<N> CoxeterTriangulation::latticeMap() const
    {
        if (N != dimension())
            throw std::invalid_argument("CoxeterTriangulation::latticeMap<" + std::to_string(N) +
                                        ">: the triangulation has dimension " + std::to_string(dimension()));
        LatticeMap<N> map{};
        for (int i = 0; i < N; ++i)
        {
            for (int j = 0; j < N; ++j)
            {
                map.matrix[i * N + j] = matrix_(i, j);
                map.inverse[i * N + j] = inverse_(i, j);
            }
            map.offset[i] = offset_(i);
        }
        return map;
    }

    template LatticeMap<2> CoxeterTriangulation::latticeMap<2>() const;
    template LatticeMap<3> CoxeterTriangulation::latticeMap<3>() const;
    template LatticeMap<4> CoxeterTriangulation::latticeMap<4>() const;
    template LatticeMap<5> CoxeterTriangulation::latticeMap<5>() const;
    template LatticeMap<6> CoxeterTriangulation::latticeMap<6>() const;
    template LatticeMap<7> CoxeterTriangulation::latticeMap<7>() const;
    template LatticeMap<8> CoxeterTriangulation::latticeMap<8>() const;
}  // namespace ompl_infeas::coxeter
