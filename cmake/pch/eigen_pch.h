// Precompiled header of the vtr libraries that link Eigen (cmake/VtrTargets.cmake).
#pragma once

#include "cmake/pch/std_pch.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
