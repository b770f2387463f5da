#pragma once
// The session file: everything the explorer restores on the next start ("No lost
// work"). JSON, versioned:
//
//   {
//     "format": "rotlab-session", "version": 1,
//     "saved_at": "2026-12-13T16:20:05.123Z",   // UTC, for the status bar
//     "clean_exit": false,                      // true only when written as the window closed
//     "rotation": [w, x, y, z],                 // unit quaternion, scalar first, canonical
//     "sequence": "ZXZ", "euler_angles_rad": [a, b, c],
//     "keyframes": [[w, x, y, z], ...],
//     "method": "slerp", "compare_all": false, "looping": true,
//     "speed_segments_per_s": 0.5, "playhead_u": 0.0, "traced_body_axis": "x",
//     "show_start_ghost": true, "gimbal_warning_band_rad": 0.1745...,
//     "keyframe_file": {"path": "/home/.../keys.json", "saved_keyframes": [[w, x, y, z], ...]},
//     "window": {"geometry": "<base64>", "state": "<base64>"}   // QMainWindow layout
//   }
//
// Numbers are written in their shortest round-trip form (at most 17 significant digits), so
// every double reads back bit for bit. Reading checks everything and refuses the whole file
// (InputError naming the field) rather than restoring half of it.

#include <rotlab/ui/rotation_model.hpp>

#include <QByteArray>
#include <QString>

#include <string>

namespace rotlab::ui::session {

inline constexpr int kSessionFormatVersion = 1;

struct SessionData {
  RotationModel::Snapshot model;
  QByteArray window_geometry;  // QWidget::saveGeometry(); empty: none
  QByteArray window_state;     // QMainWindow::saveState(); empty: none
  bool clean_exit = false;
  QString saved_at_utc;        // ISO 8601; empty: not written yet
};

/// The JSON text (ends with a newline).
std::string sessionJson(const SessionData& data);
/// Parses and checks a session; throws InputError naming the offending field.
SessionData parseSessionJson(const std::string& text);

/// Reads a file; throws IoError when the system cannot read it and InputError when it is not
/// a session, either naming the file and the problem.
SessionData readSessionFile(const QString& path);
/// Writes atomically (writeFileAtomically of atomic_file.hpp: a temporary file in the same
/// folder, fsynced, renamed over `path`); on failure the old file is untouched and
/// IoError names the path and the system's reason.
void writeTextFileAtomically(const QString& path, const std::string& text);

}  // namespace rotlab::ui::session
