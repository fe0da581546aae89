// A fixture for the "layers" check (cmake/check_layers.cmake): a model header that includes io,
// which the check must refuse. Not compiled.
#pragma once

#include "impnav/core/types.hpp"
#include "impnav/io/scenario.hpp"
