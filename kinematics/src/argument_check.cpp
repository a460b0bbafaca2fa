#include "stance/kinematics/detail/argument_check.hpp"

#include <stdexcept>
#include <string>

namespace stance::kinematics::detail {

void throwWrongSize(const char* function, const char* argument, long long actual, long long expected) {
  throw std::invalid_argument(std::string(function) + ": " + argument + " has size " + std::to_string(actual) +
                              ", expected " + std::to_string(expected));
}

void throwOutOfRange(const char* function, const char* argument, long long index, long long first, long long end) {
  throw std::invalid_argument(std::string(function) + ": " + argument + " " + std::to_string(index) +
                              " is out of range (expected " + std::to_string(first) + " to " +
                              std::to_string(end - 1) + ")");
}

}  // namespace stance::kinematics::detail
