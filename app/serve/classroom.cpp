// One session's state and the API's answers: see classroom.hpp.
#include "classroom.hpp"

#include "tokens.hpp"

#include <rotlab/exercise/check.hpp>
#include <rotlab/exercise/grade.hpp>

#include <algorithm>

namespace rotlab::serve {
namespace {

using nlohmann::json;
using namespace rotlab::exercise;

std::string dump(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

}  // namespace

std::optional<std::size_t> bestAttempt(const std::vector<double>& points) {
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!best || points[i] > points[*best]) best = i;
  return best;
}

Classroom::Classroom(ExerciseFile file, Store& store, std::string student_url)
    : file_(std::move(file)), store_(store), student_url_(std::move(student_url)) {
  file_.title = store_.session().title;  // --title, else the file's: what reports show
  json list = json::array();
  for (const Exercise& e : file_.exercises) {
    keys_.push_back(solve(e));
    const Statement st = statement(e);
    list.push_back({{"id", e.id},
                    {"statement", st.text},
                    {"points", e.points},
                    {"title", e.title.empty() ? st.title : e.title},
                    {"kind", kindName(e.kind())},
                    {"matrix", st.matrix},
                    {"answer_format", st.answer_format}});
  }
  exercises_json_ = dump({{"title", file_.title}, {"exercises", list}});
  for (StudentRow& s : store_.loadStudents()) {
    names_[s.name] = s.id;
    next_student_ = std::max(next_student_, s.id + 1);
    students_[s.id] = Student{s.id, s.name, s.secret, {}, {}};
  }
  for (AnswerRow& a : store_.loadAnswers()) {
    const std::size_t index = exerciseIndex(a.exercise);
    int& last = attempts_[{a.student, index}];
    last = std::max(last, a.attempt);
    next_seq_ = std::max(next_seq_, a.seq + 1);
    json response = responseOf(a);
    publish(std::move(a), std::move(response));
  }
}

json Classroom::responseOf(const AnswerRow& row) {
  json response = json::parse(row.verdict_json);
  response["attempt"] = row.attempt;
  response["time"] = row.time;
  return response;
}

void Classroom::publish(AnswerRow row, json response) {
  const auto student = students_.find(row.student);
  if (student != students_.end()) student->second.answers.push_back(answers_.size());
  answers_.push_back(Answer{std::move(row), std::move(response)});
}

std::size_t Classroom::exerciseIndex(const std::string& id) const {
  for (std::size_t i = 0; i < file_.exercises.size(); ++i)
    if (file_.exercises[i].id == id) return i;
  throw RequestError(404, "no exercise '" + id + "'");
}

Classroom::Caller Classroom::authenticate(std::optional<std::string_view> token) const {
  if (!token) throw RequestError(401, "no token: send the header Authorization: Bearer TOKEN");
  const auto parsed = parseToken(*token);
  if (parsed && parsed->teacher && equalInConstantTime(parsed->secret, store_.session().teacher_secret)) return {true, 0};
  if (parsed && !parsed->teacher) {
    std::lock_guard lock(mutex_);
    const auto it = students_.find(parsed->student_id);
    if (it != students_.end() && equalInConstantTime(parsed->secret, it->second.secret)) return {false, it->first};
  }
  throw RequestError(401, "the token is not valid for this session");
}

std::string Classroom::teacherToken() const { return serve::teacherToken(store_.session().teacher_secret); }

std::string Classroom::join(std::string_view body) {
  const JoinRequest request = parseJoinRequest(body);
  StudentRow row{0, request.name, newSecret(), nowIso8601()};
  Store::Ticket ticket;
  {
    std::lock_guard lock(mutex_);
    if (names_.count(row.name)) throw RequestError(409, "the name '" + row.name + "' is taken; choose another");
    row.id = next_student_++;
    names_[row.name] = row.id;
    ticket = store_.enqueue({row}, [this, row] {
      std::lock_guard publish_lock(mutex_);
      students_[row.id] = Student{row.id, row.name, row.secret, {}, {}};
    });
  }
  try {
    store_.wait(ticket);
  } catch (...) {
    std::lock_guard lock(mutex_);
    names_.erase(row.name);
    throw;
  }
  return dump({{"student", row.id}, {"token", studentToken(row.id, row.secret)}});
}

std::string Classroom::exercisesJson() const { return exercises_json_; }

std::string Classroom::answer(std::int64_t student, std::string_view body) {
  const auto now = std::chrono::steady_clock::now();
  {
    std::lock_guard lock(mutex_);
    auto& recent = students_.at(student).recent;
    while (!recent.empty() && now - recent.front() >= std::chrono::seconds(1)) recent.pop_front();
    if (recent.size() >= static_cast<std::size_t>(kAnswersPerSecondLimit))
      throw RequestError(429, "more than 20 answers in one second; wait a moment");
    recent.push_back(now);
  }
  const AnswerRequest request = parseAnswerRequest(body);
  const std::size_t index = exerciseIndex(request.exercise);
  // Kept for the whole session (twice: the report row and the reply): a bound on its size.
  if (request.answer.size() > kAnswerMaxBytes)
    throw RequestError(422, "the answer cannot be read: it is longer than " + std::to_string(kAnswerMaxBytes) +
                                " characters (a rotation needs a few dozen)");
  GradedAnswer graded;
  try {
    graded.verdict = check(file_.exercises[index], keys_[index], request.answer);
  } catch (const InputError& e) {
    throw RequestError(422, std::string("the answer cannot be read: ") + e.what());
  }
  graded.exercise_index = index;
  graded.row.exercise_id = request.exercise;
  graded.row.answer = request.answer;
  json response = json::parse(answerJson(graded));
  response.erase("line");  // the report's CSV line; here the answer's seq, in the feed

  AnswerRow row;
  row.student = student;
  row.exercise = request.exercise;
  row.answer = request.answer;
  row.time = nowIso8601();
  row.correct = graded.verdict.correct;
  row.verdict = row.correct ? "correct" : "wrong";
  row.points = graded.verdict.points;
  if (graded.verdict.diagnosis) row.mistake = info(graded.verdict.diagnosis->mistake).id;
  row.verdict_json = dump(response);
  response["time"] = row.time;
  Store::Ticket ticket;
  std::string reply;
  {
    std::lock_guard lock(mutex_);
    row.seq = next_seq_++;
    row.attempt = ++attempts_[{student, index}];
    response["attempt"] = row.attempt;
    reply = dump(response);
    ticket = store_.enqueue({row}, [this, row, response = std::move(response)]() mutable {
      std::lock_guard publish_lock(mutex_);
      publish(std::move(row), std::move(response));
    });
  }
  store_.wait(ticket);
  return reply;
}

std::string Classroom::studentAnswers(std::int64_t student) const {
  json list = json::array();
  std::lock_guard lock(mutex_);
  for (std::size_t i : students_.at(student).answers) list.push_back(answers_[i].response);
  return dump({{"answers", list}});
}

std::string Classroom::teacherInfo() const {
  std::lock_guard lock(mutex_);
  return dump({{"title", store_.session().title},
               {"student_url", student_url_},
               {"students", students_.size()},
               {"answers", answers_.size()}});
}

std::string Classroom::teacherFeed(std::int64_t after) const {
  constexpr std::size_t kMostPerResponse = 2000;  // the page asks again from "last"
  json list = json::array();
  std::lock_guard lock(mutex_);
  auto it = std::upper_bound(answers_.begin(), answers_.end(), after, [](std::int64_t seq, const Answer& a) { return seq < a.row.seq; });
  std::int64_t last = answers_.empty() ? 0 : std::max(after, answers_.back().row.seq);
  for (std::size_t n = 0; it != answers_.end() && n < kMostPerResponse; ++it, ++n) {
    const AnswerRow& a = it->row;
    list.push_back({{"seq", a.seq},
                    {"student", students_.at(a.student).name},
                    {"student_id", a.student},
                    {"exercise", a.exercise},
                    {"attempt", a.attempt},
                    {"answer", a.answer},
                    {"verdict", a.verdict},
                    {"correct", a.correct},
                    {"points", a.points},
                    {"mistake", a.mistake.empty() ? json(nullptr) : json(a.mistake)},
                    {"mistake_title", a.mistake.empty() ? json(nullptr) : json(info(parseMistake(a.mistake)).title)},
                    {"time", a.time}});
    last = a.seq;
  }
  return dump({{"answers", list}, {"last", last}});
}

std::shared_ptr<const Classroom::Summary> Classroom::summary() const {
  AnswerSheet sheet;
  std::vector<std::string> silent;  // joined, no answer yet
  std::int64_t seq = 0;
  std::size_t students = 0;
  {
    std::lock_guard lock(mutex_);
    seq = answers_.empty() ? 0 : answers_.back().row.seq;
    students = students_.size();
    {
      std::lock_guard cache(summary_mutex_);
      if (summary_ && summary_seq_ == seq && summary_students_ == students) return summary_;
    }
    for (const auto& [id, student] : students_) {
      if (student.answers.empty()) silent.push_back(student.name);
      std::map<std::string, std::vector<std::size_t>> by_exercise;  // attempts in seq order
      for (std::size_t i : student.answers) by_exercise[answers_[i].row.exercise].push_back(i);
      for (const auto& [exercise_id, attempts] : by_exercise) {
        std::vector<double> points;
        for (std::size_t i : attempts) points.push_back(answers_[i].row.points);
        const AnswerRow& best = answers_[attempts[*bestAttempt(points)]].row;
        sheet.rows.push_back({static_cast<std::size_t>(best.seq), student.name, best.exercise, best.answer});
      }
    }
  }
  std::sort(sheet.rows.begin(), sheet.rows.end(), [](const auto& a, const auto& b) { return a.line < b.line; });
  ClassReport report = grade(file_.exercises, sheet);
  // Students who joined but have not answered yet are in the report too, with no answers.
  for (const std::string& name : silent) {
    StudentResult student;
    student.student = name;
    student.max_points = report.max_points;
    report.students.push_back(student);
  }
  std::sort(report.students.begin(), report.students.end(), [](const auto& a, const auto& b) { return a.student < b.student; });
  auto made = std::make_shared<Summary>();
  made->etag = "\"" + std::to_string(seq) + "-" + std::to_string(students) + "\"";
  made->json = reportJson(report, file_);
  made->csv = reportCsv(report, file_);
  std::lock_guard cache(summary_mutex_);
  if (!summary_ || summary_seq_ < seq || (summary_seq_ == seq && summary_students_ < students)) {
    summary_ = made;
    summary_seq_ = seq;
    summary_students_ = students;
  }
  return made;
}

}  // namespace rotlab::serve
