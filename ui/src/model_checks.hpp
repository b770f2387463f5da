#pragma once
// The RotationModel's input checks: each throws rotlab::InputError naming the bad value.

#include <rotlab/ui/rotation_model.hpp>

#include <cstddef>

namespace rotlab::ui {

void requireFinite(double value, const char* what);
/// `index` is one of [0, size).
void requireIndex(int index, std::size_t size, const char* what);
/// Everything RotationModel::restore() takes over: finite values in range, the angles
/// describing the rotation, a known method and traced axis.
void checkSnapshot(const RotationModel::Snapshot& s);

}  // namespace rotlab::ui
