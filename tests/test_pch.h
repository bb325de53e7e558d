// Headers precompiled once for every test program (tests/CMakeLists.txt, vtr_test): GoogleTest,
// the standard library parts most tests use, Eigen and nlohmann-json. Parsing these is about a
// quarter of a test file's compile time. Each test still includes what it uses; this file only
// makes the second and later parses free.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
