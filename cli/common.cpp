#include <iostream>

#include "cli/commands.h"

namespace kosei::cli {

int fail(const std::string& message) {
  std::cerr << "kosei-cli: " << message << "\n";
  return 1;
}

int usage_error(const std::string& message, const std::string& usage) {
  std::cerr << "kosei-cli: " << message << "\n" << usage;
  return 2;
}

}  // namespace kosei::cli
