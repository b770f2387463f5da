#pragma once
// The state of one `rotlab serve` session, without HTTP: the exercise file and its keys, the
// students, every answer, the rate limit and the teacher's summary. Every request of the API
// is one member function returning the JSON body or throwing RequestError (status, message).
// Writes go through the Store and become visible (to the feed, the summary, a student's own
// list) only once committed, in the order of their sequence numbers.

#include "request_text.hpp"
#include "store.hpp"

#include <rotlab/exercise/exercise.hpp>
#include <rotlab/exercise/io.hpp>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace rotlab::serve {

inline constexpr int kAnswersPerSecondLimit = 20;
/// The longest answer text graded (longer: 422, not stored).
inline constexpr std::size_t kAnswerMaxBytes = 4096;

/// Of several attempts, the one a report grades: the most points; the earliest among equals.
/// `points` by attempt order; returns the index, or nullopt for none.
std::optional<std::size_t> bestAttempt(const std::vector<double>& points);

class Classroom {
 public:
  /// Loads the students and answers already in `store`.
  Classroom(exercise::ExerciseFile file, Store& store, std::string student_url);

  struct Caller {
    bool teacher = false;
    std::int64_t student = 0;
  };
  /// The caller of a bearer token; RequestError 401 without a token or with a wrong one.
  Caller authenticate(std::optional<std::string_view> token) const;
  std::string teacherToken() const;

  std::string join(std::string_view body);                       // POST /api/join (201)
  std::string exercisesJson() const;                             // GET /api/exercises
  std::string answer(std::int64_t student, std::string_view body);  // POST /api/answers
  std::string studentAnswers(std::int64_t student) const;        // GET /api/answers
  std::string teacherInfo() const;                               // GET /api/teacher/info
  std::string teacherFeed(std::int64_t after) const;             // GET /api/teacher/answers

  struct Summary {
    std::string etag;  // quoted, changes with every committed answer
    std::string json;  // reportJson over each student's best attempts (and joined students without)
    std::string csv;   // reportCsv of the same
  };
  std::shared_ptr<const Summary> summary() const;  // GET /api/teacher/summary, grades.csv

 private:
  struct Student {
    std::int64_t id = 0;
    std::string name;
    std::string secret;
    std::vector<std::size_t> answers;  // into answers_, by seq
    std::deque<std::chrono::steady_clock::time_point> recent;  // the last answers' times
  };
  struct Answer {
    AnswerRow row;
    nlohmann::json response;  // the body POST /api/answers sent
  };
  static nlohmann::json responseOf(const AnswerRow& row);  // verdict_json + attempt, time
  void publish(AnswerRow row, nlohmann::json response);
  std::size_t exerciseIndex(const std::string& id) const;  // RequestError 404

  exercise::ExerciseFile file_;
  std::vector<exercise::Key> keys_;
  Store& store_;
  std::string student_url_;
  std::string exercises_json_;

  mutable std::mutex mutex_;
  std::map<std::int64_t, Student> students_;                     // committed students
  std::unordered_map<std::string, std::int64_t> names_;          // taken (also while committing)
  std::map<std::pair<std::int64_t, std::size_t>, int> attempts_; // (student, exercise) -> last attempt
  std::vector<Answer> answers_;                                   // committed, by seq
  std::int64_t next_student_ = 1;
  std::int64_t next_seq_ = 1;

  mutable std::mutex summary_mutex_;
  mutable std::shared_ptr<const Summary> summary_;
  mutable std::int64_t summary_seq_ = -1;  // what summary_ was made of
  mutable std::size_t summary_students_ = 0;
};

}  // namespace rotlab::serve
