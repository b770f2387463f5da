#include "help_texts.hpp"

#include <QCoreApplication>

namespace rotlab::ui {

QString quickHelpHtml() {
  return QCoreApplication::translate(
      "MainWindow",
      "<p><b>One rotation, four pictures.</b> Every editor on the right changes the same rotation; every "
      "pane shows it.</p>"
      "<ul><li><b>Aircraft</b>: body axes x' (nose), y' (left wing), z' (up) and the world axes "
      "(x red, y green, z blue).</li>"
      "<li><b>Euler gimbals</b>: one ring per angle, outermost = first rotation. Near the singular middle "
      "angle two rings align and turn the aircraft about the same axis: gimbal lock.</li>"
      "<li><b>Rotation axis</b>: Euler's rotation theorem - every rotation turns about one axis "
      "(eq. (11)-(15)).</li>"
      "<li><b>Sphere</b>: where the traced body axis goes during the animation, for each interpolation "
      "method; marks at equal time steps show the speed.</li></ul>"
      "<p><b>Mouse</b></p>"
      "<ul><li><b>Aircraft</b>: drag the aircraft to turn it (an arcball: a full circle of the mouse brings "
      "it back); with Shift it turns about a world axis, with Ctrl about a body axis.</li>"
      "<li><b>Euler gimbals</b>: drag a ring to change that angle; the other two stay.</li>"
      "<li><b>Rotation axis</b>: drag the tip of r to move the axis (the angle stays); drag the angle arc "
      "to change the angle.</li>"
      "<li><b>Sphere</b>: drag the traced point to turn it along the shortest arc; drag a keyframe mark to "
      "edit that keyframe.</li>"
      "<li><b>Every pane</b>: drag the background or Alt-drag to orbit the view, right-drag to zoom, "
      "middle-drag to pan, 'r' fits the view.</li></ul>"
      "<p>Ctrl+Z undoes the last change of the rotation, sequence or keyframes (a whole drag at once), "
      "Ctrl+Shift+Z redoes it (Edit menu).</p>"
      "<p>Space plays the animation, Ctrl+K adds a keyframe, Ctrl+E exports, F11 full screen.</p>"
      "<p><b>Exercises</b>: while an exercise is posed (Exercise panel, practice mode, a lesson step), the "
      "numbers of its answer show as <b>?</b> everywhere, hidden until you check your answer: type it in "
      "the Exercise panel and press Check, or press Show solution. The panes still show the rotation, and "
      "the other editors work as usual.</p>"
      "<p><b>Lessons</b> (Lesson menu): with two screens the slide goes full screen on the projector and "
      "the presenter view (current and next step, speaker notes, clock, timer) opens on this screen; N "
      "hides or shows the notes there. The slide never shows speaker notes: with one screen N opens them "
      "in a window of their own (the hall may see it) and N again closes it.</p>");
}

QString aboutHtml() {
  return QCoreApplication::translate(
             "MainWindow",
             "<h3>rotlab %1</h3><p>Learn and teach 3D rotations: rotation matrices, Euler angles "
             "(all 24 conventions), axis-angle, quaternions and their interpolation, after the "
             "lecture \"Rotations in Computer Graphics\".</p>"
             "<p>Conventions: right-handed, column vectors, active rotations v' = R v; "
             "quaternions scalar first (w, x, y, z); angles in degrees.</p>"
             "<p>Built with Qt %2 and VTK.</p>")
      .arg(QStringLiteral(ROTLAB_GUI_VERSION), QString::fromLatin1(qVersion()));
}

}  // namespace rotlab::ui
