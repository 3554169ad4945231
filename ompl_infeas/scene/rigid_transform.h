#ifndef OMPL_INFEAS_SCENE_RIGID_TRANSFORM_H
#define OMPL_INFEAS_SCENE_RIGID_TRANSFORM_H

/// \file
/// \brief Rigid transforms as plain arrays (rotation row-major, then translation), templated on
/// the number type: float for batch checking on the GPU, double on the host for verification.

#include <cmath>

#include "ompl_infeas/core/host_device.h"
#include "ompl_infeas/core/portable_trig.h"

namespace ompl_infeas::scene
{
    template <class Real>
    struct RigidTransform
    {
        Real r[9];  // row-major rotation
        Real t[3];
    };

    template <class Real>
    OMPL_INFEAS_HD inline RigidTransform<Real> identityTransform()
    {
        return RigidTransform<Real>{{1, 0, 0, 0, 1, 0, 0, 0, 1}, {0, 0, 0}};
    }

    /// \brief a * b (apply b first).
    template <class Real>
    OMPL_INFEAS_HD inline RigidTransform<Real> compose(const RigidTransform<Real> &a, const RigidTransform<Real> &b)
    {
        RigidTransform<Real> c;
        for (int i = 0; i < 3; ++i)
        {
            for (int j = 0; j < 3; ++j)
                c.r[3 * i + j] = a.r[3 * i] * b.r[j] + a.r[3 * i + 1] * b.r[3 + j] + a.r[3 * i + 2] * b.r[6 + j];
            c.t[i] = a.r[3 * i] * b.t[0] + a.r[3 * i + 1] * b.t[1] + a.r[3 * i + 2] * b.t[2] + a.t[i];
        }
        return c;
    }

    /// \brief out = T p.
    template <class Real>
    OMPL_INFEAS_HD inline void transformPoint(const RigidTransform<Real> &T, const Real *p, Real *out)
    {
        for (int i = 0; i < 3; ++i)
            out[i] = T.r[3 * i] * p[0] + T.r[3 * i + 1] * p[1] + T.r[3 * i + 2] * p[2] + T.t[i];
    }

    /// \brief out = T^-1 p (rotation transposed).
    template <class Real>
    OMPL_INFEAS_HD inline void inverseTransformPoint(const RigidTransform<Real> &T, const Real *p, Real *out)
    {
        const Real d[3] = {p[0] - T.t[0], p[1] - T.t[1], p[2] - T.t[2]};
        for (int i = 0; i < 3; ++i)
            out[i] = T.r[i] * d[0] + T.r[3 + i] * d[1] + T.r[6 + i] * d[2];
    }

    /// \brief Rotation by \e angle about the unit \e axis (Rodrigues), no translation.
    template <class Real>
    OMPL_INFEAS_HD inline RigidTransform<Real> axisRotation(const Real *axis, Real angle)
    {
        // The portable functions: the CPU and the CUDA kernels must pose the links alike.
        Real s, c;
        portableSinCos(angle, s, c);
        const Real v = Real(1) - c;
        const Real x = axis[0], y = axis[1], z = axis[2];
        return RigidTransform<Real>{{c + x * x * v, x * y * v - z * s, x * z * v + y * s,  //
                                     y * x * v + z * s, c + y * y * v, y * z * v - x * s,  //
                                     z * x * v - y * s, z * y * v + x * s, c + z * z * v},
                                    {0, 0, 0}};
    }

    /// \brief Translation by \e distance along \e axis, no rotation.
    template <class Real>
    OMPL_INFEAS_HD inline RigidTransform<Real> axisTranslation(const Real *axis, Real distance)
    {
        return RigidTransform<Real>{{1, 0, 0, 0, 1, 0, 0, 0, 1},
                                    {axis[0] * distance, axis[1] * distance, axis[2] * distance}};
    }

    /// \brief The same transform in another number type.
    template <class To, class From>
    OMPL_INFEAS_HD inline RigidTransform<To> convertTransform(const RigidTransform<From> &a)
    {
        RigidTransform<To> b;
        for (int i = 0; i < 9; ++i)
            b.r[i] = static_cast<To>(a.r[i]);
        for (int i = 0; i < 3; ++i)
            b.t[i] = static_cast<To>(a.t[i]);
        return b;
    }
}  // namespace ompl_infeas::scene

#endif
