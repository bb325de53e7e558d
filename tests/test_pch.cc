// The translation unit that owns tests/test_pch.h's precompiled header (see tests/CMakeLists.txt).
#include "tests/test_pch.h"
