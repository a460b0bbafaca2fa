// viewer_fixture_plan OUT.json: the glass fixture plan for the browser test.
#include <iostream>

#include "fixture_plan.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: viewer_fixture_plan OUT.json\n";
    return 2;
  }
  try {
    stance::viewer::testing::writeGlassPlan(argv[1]);
  } catch (const std::exception& e) {
    std::cerr << "viewer_fixture_plan: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
