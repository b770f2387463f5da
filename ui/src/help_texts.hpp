#pragma once
// The texts of the Help menu (rich text for QMessageBox).

#include <QString>

namespace rotlab::ui {

/// Help > Quick help: what each pane shows and the mouse and keyboard controls.
QString quickHelpHtml();
/// Help > About rotlab: the version, the conventions, the Qt version.
QString aboutHtml();

}  // namespace rotlab::ui
