#pragma once
// Shared set-up of the posture tests: the catalogue's scene (posture_catalogue.hpp)
// and GoogleTest.
#include <gtest/gtest.h>

#include "posture_catalogue.hpp"
