//===- main.cpp - rtgen entry point ---------------------------------------===//
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "rtgen/driver/driver.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    return rtgen::run_rtgen(args, std::cout, std::cerr);
  } catch (const std::exception& e) {
    std::cerr << "rtgen: internal error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "rtgen: internal error\n";
  }
  return rtgen::kExitInternal;
}
