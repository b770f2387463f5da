#pragma once
// Everything of the rotlab rotation library.
#include <rotlab/align.hpp>
#include <rotlab/angle.hpp>
#include <rotlab/arcball.hpp>
#include <rotlab/axis_angle.hpp>
#include <rotlab/euler.hpp>
#include <rotlab/interpolation.hpp>
#include <rotlab/matrix.hpp>
#include <rotlab/presets.hpp>
#include <rotlab/quaternion.hpp>
#include <rotlab/random.hpp>
#include <rotlab/rotation.hpp>
#include <rotlab/text_form.hpp>
#include <rotlab/error.hpp>
#include <rotlab/types.hpp>
