// Wrapper for the first include of Eigen (and of odeint).
//
// g++ 12 at -O1 and above raises -Wuninitialized / -Wmaybe-uninitialized inside Eigen's copy
// constructor after inlining fixed-size matrices into odeint's steppers; SYSTEM include
// directories do not silence a warning that fires at the point of instantiation, so it is
// disabled here, around the includes, for GCC only.
#pragma once

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <Eigen/Core>
#include <Eigen/Dense>

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
