//===- ode_library.hpp - dInitODE2 / dCloseODE for every cell -----*- C++ -*-===//
//
// ODE must be initialised (dInitODE2) before any world is made and closed
// (dCloseODE) after the last is destroyed. ODE counts its own initialisations but
// not thread-safely, so every OdeLibrary object does its pair under one mutex;
// a CellModel holds one for its lifetime, declared before any ODE object.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_SIL_CELL_SRC_ODE_LIBRARY_HPP_
#define RTGEN_SIL_CELL_SRC_ODE_LIBRARY_HPP_

#include <ode/ode.h>

#include <type_traits>

namespace rtgen_sil::internal {

static_assert(std::is_same_v<dReal, double>, "the cell needs ODE built in double precision (dDOUBLE)");

class OdeLibrary {
 public:
  OdeLibrary();
  ~OdeLibrary();
  OdeLibrary(const OdeLibrary&) = delete;
  OdeLibrary& operator=(const OdeLibrary&) = delete;
};

}  // namespace rtgen_sil::internal

#endif  // RTGEN_SIL_CELL_SRC_ODE_LIBRARY_HPP_
