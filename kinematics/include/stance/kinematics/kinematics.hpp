#pragma once
/// @file
/// Everything of stance::kinematics in one include.
#include "stance/kinematics/center_of_mass.hpp"
#include "stance/kinematics/configuration.hpp"
#include "stance/kinematics/forward_kinematics.hpp"
#include "stance/kinematics/jacobians.hpp"
#include "stance/kinematics/model.hpp"
#include "stance/kinematics/reach.hpp"
#include "stance/kinematics/spatial.hpp"
#include "stance/kinematics/static_torques.hpp"
#include "stance/kinematics/urdf_loader.hpp"
