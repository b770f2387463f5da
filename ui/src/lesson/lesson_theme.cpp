#include "lesson/lesson_theme.hpp"

#include <cmath>

namespace rotlab::ui::lesson_theme {

QString css(const QColor& color) { return color.name(QColor::HexRgb); }

QString windowStyleSheet(double scale) {
  auto px = [scale](int size) { return QString::number(static_cast<int>(std::lround(size * scale))); };
  return QStringLiteral(
             "QMainWindow, QDockWidget, QScrollArea, QScrollArea > QWidget > QWidget { background: %1; color: %2; }"
             "QDockWidget { font-size: %4px; }"
             "QDockWidget::title { background: #1b2430; color: %3; padding: 6px; font-weight: bold; }"
             "QLabel, QCheckBox, QRadioButton, QGroupBox { color: %2; font-size: %4px; }"
             "QLineEdit, QSpinBox, QDoubleSpinBox, QComboBox, QPlainTextEdit, QTextEdit {"
             "  background: #1b2430; color: %2; border: 2px solid #5a6878; font-size: %4px; padding: 4px; }"
             "QListView, QTableView, QTreeView { background: #1b2430; color: %2; border: 2px solid #5a6878;"
             "  font-size: %4px; selection-background-color: #324052; selection-color: %3; }"
             "QPushButton, QToolButton { background: #263140; color: %2; border: 2px solid #5a6878;"
             "  font-size: %4px; padding: 6px 12px; }"
             "QPushButton:focus, QLineEdit:focus, QSpinBox:focus, QDoubleSpinBox:focus { border-color: %3; }"
             "QSlider::groove:horizontal { height: %5px; background: #3a4656; border-radius: 3px; }"
             "QSlider::handle:horizontal { width: %6px; margin: -%7px 0; background: %3; border-radius: 4px; }"
             // A disabled slider (a hidden answer's) must not look like one set to its value.
             "QSlider::groove:horizontal:disabled { background: #2a3440; }"
             "QSlider::handle:horizontal:disabled { background: #3a4656; }"
             "QTabBar::tab { background: #1b2430; color: %2; font-size: %4px; padding: 6px 14px; }"
             "QTabBar::tab:selected { background: #324052; color: %3; }"
             "QMenuBar { background: #1b2430; color: %2; }"
             "QMenuBar::item:selected { background: #324052; }"
             "QMenu { background: #1b2430; color: %2; }"
             "QMenu::item:selected { background: #324052; }"
             "QToolTip { background: #1b2430; color: %2; border: 1px solid %3; }"
             "QScrollBar:vertical { background: #1b2430; width: %8px; margin: 0; }"
             "QScrollBar:horizontal { background: #1b2430; height: %8px; margin: 0; }"
             "QScrollBar::handle { background: #3a4656; border-radius: 4px; min-width: %9px; min-height: %9px; }"
             "QScrollBar::handle:hover { background: #5a6878; }"
             "QScrollBar::add-line, QScrollBar::sub-line { width: 0; height: 0; }"
             "QScrollBar::add-page, QScrollBar::sub-page { background: none; }")
      .arg(css(kBackground), css(kText), css(kTitle), px(kEditorPx), px(8), px(22), px(8), px(12), px(28));
}

}  // namespace rotlab::ui::lesson_theme
