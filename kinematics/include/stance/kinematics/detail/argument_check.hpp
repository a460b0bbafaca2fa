#pragma once
// Checks at the kinematics and collision entry points: a vector of the wrong size, a
// Data made for another model or an index out of range would read or write out of
// bounds, so each throws std::invalid_argument naming the function, the argument and
// what was expected. One comparison each, taken on every call of the hot paths.
#include <cstddef>

#include "stance/kinematics/model.hpp"

namespace stance::kinematics::detail {

[[noreturn]] void throwWrongSize(const char* function, const char* argument, long long actual, long long expected);
[[noreturn]] void throwOutOfRange(const char* function, const char* argument, long long index, long long first,
                                  long long end);

inline void checkSize(const char* function, const char* argument, long long actual, long long expected) {
  if (actual != expected) [[unlikely]] throwWrongSize(function, argument, actual, expected);
}

// first <= index < end.
inline void checkIndex(const char* function, const char* argument, long long index, long long end,
                       long long first = 0) {
  if (index < first || index >= end) [[unlikely]] throwOutOfRange(function, argument, index, first, end);
}

// `data` was made for `model` (as far as its sizes tell).
inline void checkData(const char* function, const Model& model, const Data& data) {
  checkSize(function, "data (bodies of its model)", static_cast<long long>(data.worldFromBody.size()),
            model.bodyCount());
  checkSize(function, "data (velocity coordinates of its model)", data.jointJacobians.cols(), model.nv);
}

}  // namespace stance::kinematics::detail
