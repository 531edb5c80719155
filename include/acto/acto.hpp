#pragma once
// acto: the whole library. Module umbrellas: acto/mechanics.hpp, acto/graph.hpp, acto/stats.hpp.
#include "acto/mechanics.hpp"
#if __has_include("acto/graph.hpp")
#include "acto/graph.hpp"
#endif
#if __has_include("acto/stats.hpp")
#include "acto/stats.hpp"
#endif
