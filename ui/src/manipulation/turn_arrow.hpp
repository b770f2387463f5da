#pragma once
// A curved arrow drawn while something is dragged about an axis through the origin (a
// gimbal ring, a point over the sphere): an arc from a start point through an angle, with a
// cone at its end pointing the way it turns; in kDragFeedbackRgb, unlit (flat colour). It
// lives in a scene's main renderer only while shown. No VTK in this header.

#include <rotlab/ui/scene.hpp>

#include <rotlab/types.hpp>

#include <memory>

namespace rotlab::ui {

class TurnArrow {
 public:
  /// The arrow for `scene`'s renderer (the scene must outlive it); hidden.
  explicit TurnArrow(Scene& scene);
  ~TurnArrow();
  TurnArrow(TurnArrow&&) noexcept;
  TurnArrow& operator=(TurnArrow&&) noexcept;

  /// The arc from `start` turned about the unit `axis` (through the origin) by 0 .. angle_rad
  /// (right hand; the sign gives the sense), its head at the end.
  void show(const Vec3& axis, const Vec3& start, double angle_rad);
  void hide();
  bool visible() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rotlab::ui
