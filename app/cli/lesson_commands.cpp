// rotlab lesson check|list|export: argument handling and printing; the lesson itself is
// rotlab::lesson, the pictures are rotlab-gui's (--export-lesson).
#include "lesson_commands.hpp"

#include "cli.hpp"
#include "commands.hpp"
#include "output.hpp"

#include <rotlab/lesson/lesson.hpp>
#include <rotlab/exercise/exercise.hpp>
#include <rotlab/support/text.hpp>

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace rotlab::cli {
namespace {

namespace fs = std::filesystem;


fs::path executableDir() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::path() : self.parent_path();
}

/// What a step sets, in a few words: "keyframes 3 (slerp, plays), exercise euler-80".
std::string stepSummary(const lesson::Step& step) {
  std::string s;
  const auto add = [&](const std::string& part) { s += (s.empty() ? "" : ", ") + part; };
  if (step.rotation) add("rotation");
  if (step.sequence) add("sequence " + step.sequence->name());
  if (!step.keyframes.empty()) {
    std::string k = "keyframes " + std::to_string(step.keyframes.size());
    if (step.method) k += " (" + keyword(*step.method) + (step.play ? ", plays" : "") + ")";
    else if (step.play) k += " (plays)";
    add(k);
  }
  if (step.matrix) add(step.matrix->matrix_class == MatrixClass::Rotation ? "matrix (a rotation)" : "matrix (not a rotation)");
  if (step.exercise) add("exercise " + step.exercise->id);
  if (step.camera) add("camera");
  if (!step.panes.empty()) {
    std::string p = "panes ";
    for (std::size_t i = 0; i < step.panes.size(); ++i) p += (i ? "," : "") + keyword(step.panes[i]);
    add(p);
  }
  if (!step.try_text.empty()) add("try");
  return s;
}

std::string lessonListing(const lesson::Lesson& lesson, const std::string& name) {
  std::string out = name + ": ";
  if (!lesson.title.empty()) out += "\"" + lesson.title + "\", ";
  out += std::to_string(lesson.steps.size()) + (lesson.steps.size() == 1 ? " step\n" : " steps\n");
  for (const auto& step : lesson.steps) {
    char number[16];
    std::snprintf(number, sizeof number, "%3d  ", step.number);
    out += number + step.title + "\n";
    const std::string summary = stepSummary(step);
    if (!summary.empty()) out += "       " + summary + "\n";
  }
  return out;
}

/// "1920x1080" -> "" when fine, else the problem (for Option::check).
std::string sizeProblem(const std::string& text) {
  const std::size_t x = text.find('x');
  int w = 0, h = 0;
  const auto number = [](std::string_view s, int& value) {
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    return !s.empty() && ec == std::errc() && ptr == s.data() + s.size();
  };
  if (x == std::string::npos || !number(std::string_view(text).substr(0, x), w) ||
      !number(std::string_view(text).substr(x + 1), h))
    return "'" + text + "' is not a size; expected WIDTHxHEIGHT in pixels, e.g. 1920x1080";
  if (w < 160 || h < 120 || w > 8192 || h > 8192)
    return "'" + text + "' is outside 160x120 ... 8192x8192 pixels";
  return {};
}

struct ExportOptions {
  std::string file, out, size, pdf, per_page, title, page_size;
  bool notes = false, key = false;
};

}  // namespace

std::vector<std::pair<CLI::App*, std::function<int()>>> addLessonCommands(CLI::App& app) {
  std::vector<std::pair<CLI::App*, std::function<int()>>> commands;
  CLI::App* lesson_cmd = app.add_subcommand(
      "lesson", "Lessons for classroom mode: check a lesson file (check), the shipped lecture (list), pictures or a PDF handout of every step (export)");
  lesson_cmd->require_subcommand(1);

  auto check_file = std::make_shared<std::string>();
  CLI::App* check = lesson_cmd->add_subcommand("check", "Check a lesson file and print its steps (exit 2 with the step, key and line of a problem)");
  check->add_option("file", *check_file, "The lesson file (Markdown with a header per step)")->required()->type_name("FILE");
  check->footer("Example:\n  rotlab lesson check lessons/lecture.md\n  rotlab gui --lesson lessons/lecture.md --step 5");
  const auto run_check = [check_file] {
    const lesson::Lesson lesson = lesson::loadLesson(*check_file);
    writeStdout(lessonListing(lesson, *check_file));
    writeStdout("ok: " + std::to_string(lesson.steps.size()) + " steps, no problem found\n");
    return kExitOk;
  };

  CLI::App* list = lesson_cmd->add_subcommand("list", "Print where the shipped lesson (the lecture, in its order) is, and its steps");
  const auto run_list = [] {
    const fs::path path = lesson::shippedLessonPath(executableDir());
    if (path.empty())
      throw InputError("the shipped lesson lecture.md is neither in ../share/rotlab/lessons beside rotlab nor in the source tree");
    writeStdout(lessonListing(lesson::loadLesson(path), path.string()));
    return kExitOk;
  };

  auto export_options = std::make_shared<ExportOptions>();
  CLI::App* export_cmd = lesson_cmd->add_subcommand(
      "export", "Render every step of a lesson to PNG (--out) or a PDF handout (--pdf) (runs rotlab-gui --export-lesson)");
  export_cmd->add_option("file", export_options->file, "The lesson file")->required()->type_name("FILE");
  export_cmd->add_option("--out", export_options->out, "The folder for step-01.png, step-02.png, ...")->type_name("DIR");
  export_cmd->add_option("--size", export_options->size, "Picture size of the PNGs in pixels (default: rotlab-gui's)")
      ->type_name("WxH")
      ->check([](const std::string& text) { return sizeProblem(text); });
  export_cmd->add_option("--pdf", export_options->pdf, "A handout to print: one PDF, a title page, then every step")
      ->type_name("FILE.pdf");
  export_cmd->add_option("--per-page", export_options->per_page, "Steps per page of the handout: 1 (default) or 2 (a step too long for half a page gets a whole one)")
      ->type_name("1|2")
      ->check([](const std::string& text) {
        return text == "1" || text == "2" ? std::string() : "must be 1 or 2, got '" + text + "'";
      });
  export_cmd->add_flag("--notes", export_options->notes, "The handout shows each step's speaker notes under it");
  export_cmd->add_flag("--key", export_options->key,
                       "The handout ends with the exercises' keys and worked solutions (Answers), never beside a question");
  export_cmd->add_option("--title", export_options->title, "The handout's title (default: the lesson's)")->type_name("TEXT");
  export_cmd->add_option("--page-size", export_options->page_size, "The handout's paper: A4 (default) or letter")
      ->type_name("A4|letter")
      ->check([](const std::string& text) {
        const std::string lower = support::toLower(text);
        return lower == "a4" || lower == "letter" ? std::string() : "must be A4 or letter, got '" + text + "'";
      });
  export_cmd->footer(
      "At least one of --out and --pdf (both may be given). The handout (A4 portrait unless\n"
      "--page-size letter) shows each step's title, text and formulas (as text), its panes drawn\n"
      "from the step's state (as vectors), its try line, and page numbers; no speaker notes\n"
      "unless --notes, no exercise keys unless --key (then on Answers pages at the end). It is\n"
      "written whole or not at all, into a folder that must exist. --per-page, --notes, --key,\n"
      "--title and --page-size are for the handout; --size for the PNGs.\n"
      "Examples:\n  rotlab lesson export lessons/lecture.md --out web/lecture --size 1920x1080\n"
      "  rotlab lesson export lessons/lecture.md --pdf lecture.pdf --per-page 2 --key");
  const auto run_export = [export_options, export_cmd] {
    const ExportOptions& o = *export_options;
    const auto given = [&](const char* name) { return export_cmd->count(name) > 0; };
    if (o.out.empty() && o.pdf.empty())
      throw InputError("`rotlab lesson export` needs --out DIR (PNGs), --pdf FILE.pdf (a handout) or both");
    if (o.pdf.empty())
      for (const char* name : {"--per-page", "--notes", "--key", "--title", "--page-size"})
        if (given(name)) throw InputError(std::string(name) + " is for the handout: give --pdf FILE.pdf");
    if (o.out.empty() && given("--size"))
      throw InputError("--size is for the PNGs of --out DIR (the handout's paper is --page-size)");
    // Every problem of the file is found here, before any window or GPU is touched.
    lesson::loadLesson(o.file);
    const fs::path dir = executableDir();
    if (dir.empty() || ::access((dir / "rotlab-gui").c_str(), X_OK) != 0)
      throw InputError("`rotlab lesson export` draws with the GUI program rotlab-gui, which is not beside rotlab" +
                       (dir.empty() ? std::string() : " in " + dir.string()) +
                       " (build rotlab with -DROTLAB_BUILD_GUI=ON)");
    std::vector<std::string> args{"gui", "--export-lesson", o.file};
    const auto pass = [&](const char* name, const std::string& value) {
      if (!given(name)) return;
      args.emplace_back(name);
      args.push_back(value);
    };
    pass("--out", o.out);
    pass("--size", o.size);
    pass("--pdf", o.pdf);
    pass("--per-page", o.per_page);
    pass("--title", o.title);
    pass("--page-size", o.page_size);
    if (o.notes) args.emplace_back("--notes");
    if (o.key) args.emplace_back("--key");
    return handOverToGui(args);
  };
  commands.emplace_back(lesson_cmd, [=]() -> int {
    if (check->parsed()) return run_check();
    if (list->parsed()) return run_list();
    if (export_cmd->parsed()) return run_export();
    throw UsageError("`rotlab lesson` needs check, list or export (see `rotlab lesson --help`)");
  });
  return commands;
}

}  // namespace rotlab::cli
