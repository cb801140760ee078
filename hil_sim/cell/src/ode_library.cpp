//===- ode_library.cpp - dInitODE2 / dCloseODE for every cell -------------===//
#include "ode_library.hpp"

#include <mutex>
#include <stdexcept>

namespace rtgen_sil::internal {
namespace {

std::mutex& ode_mutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

OdeLibrary::OdeLibrary() {
  const std::lock_guard<std::mutex> lock(ode_mutex());
  if (dInitODE2(0) == 0) throw std::runtime_error("ODE: dInitODE2 failed");
  // The calling thread's collision data (a no-op when ODE was built without TLS).
  if (dAllocateODEDataForThread(dAllocateMaskAll) == 0) {
    dCloseODE();
    throw std::runtime_error("ODE: dAllocateODEDataForThread failed");
  }
}

OdeLibrary::~OdeLibrary() {
  const std::lock_guard<std::mutex> lock(ode_mutex());
  dCloseODE();
}

}  // namespace rtgen_sil::internal
