// Precompiled header of the vtr libraries that link the engine (Bullet, yaml-cpp, nlohmann-json;
// cmake/VtrTargets.cmake). Flight code never gets it: it links none of these.
#pragma once

#include "cmake/pch/eigen_pch.h"

#include <btBulletDynamicsCommon.h>
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>
