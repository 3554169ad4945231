#ifndef OMPL_INFEAS_COXETER_COXETER_TRIANGULATION_H
#define OMPL_INFEAS_COXETER_COXETER_TRIANGULATION_H

#include <Eigen/Core>

#include "ompl_infeas/coxeter/lattice_map.h"

namespace ompl_infeas::coxeter
{
    /// \brief A Coxeter triangulation of type A~n of R^n (2 <= n <= 8): the lattice map
    /// x = M y + offset, with the permutahedral simplices of simplex.h in lattice coordinates.
    ///
    /// Built either by GUDHI's construction (the Cartan matrix of A_n, eigen-decomposed, see
    /// facts.md) scaled by lambda, or from any invertible matrix and offset, which reproduces a
    /// GUDHI triangulation exactly when given its matrix() and offset().
    class CoxeterTriangulation
    {
    public:
        /// \brief GUDHI's A~n matrix times \e lambda (the simplex size), and \e offset.
        /// Throws std::invalid_argument for a bad dimension, lambda or offset size.
        static CoxeterTriangulation coxeter(int dimension, double lambda, const Eigen::VectorXd &offset);

        /// \brief A user matrix (the lattice-to-space map, scale included) and offset.
        /// Throws std::invalid_argument unless the matrix is square, 2..8 wide, finite and
        /// well conditioned, and the offset has its size.
        CoxeterTriangulation(const Eigen::MatrixXd &matrix, const Eigen::VectorXd &offset);

        /// \brief The ambient dimension n.
        int dimension() const
        {
            return static_cast<int>(offset_.size());
        }

        const Eigen::MatrixXd &matrix() const
        {
            return matrix_;
        }

        const Eigen::VectorXd &offset() const
        {
            return offset_;
        }

        /// \brief The triangulation k times finer (matrix / k, same offset). Every simplex of this
        /// one is a union of simplices of the refined one, which batch triangulation relies on.
        CoxeterTriangulation refined(int k) const;

        /// \brief The plain-data map for code compiled for dimension N; throws if N differs.
        template <int N>
        LatticeMap<N> latticeMap() const;

    private:
        Eigen::MatrixXd matrix_;
        Eigen::MatrixXd inverse_;
        Eigen::VectorXd offset_;
    };
}  // namespace ompl_infeas::coxeter

#endif
