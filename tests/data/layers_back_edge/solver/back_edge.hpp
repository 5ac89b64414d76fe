#pragma once
// A solver header that reaches up into the scene layer: the layer check must refuse it.
#include "libdem/scene/scene_config.hpp"
