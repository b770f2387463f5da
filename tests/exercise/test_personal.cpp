// Personal sheets: the roster CSV, each student's variants (reproducible, their own, never
// degenerate), their keys recomputed by the test's own arithmetic (own_math.hpp) from the key
// file's question numbers, and grading each row against its own student's variant.
#include "own_math.hpp"

#include <rotlab/error.hpp>
#include <rotlab/exercise/check.hpp>
#include <rotlab/exercise/grade.hpp>
#include <rotlab/exercise/io.hpp>
#include <rotlab/exercise/roster.hpp>
#include <rotlab/exercise/variants.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

namespace personal_test {

using namespace rotlab;
using namespace rotlab::exercise;
using nlohmann::json;

// ---------------------------------------------------------------------------------------------
// The roster

std::string rosterError(const std::string& text) {
  try {
    parseRoster(text, "roster.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Roster, ReadsIdsAndNamesInAnyColumnOrder) {
  const auto students = parseRoster("\xEF\xBB\xBF# class 3b\nName,email,ID\n\"Noether, Emmy\",e@x.org,s02\n\nAda Lovelace,,s01\n,,x-3.b_\n", "r.csv");
  ASSERT_EQ(students.size(), 3u);
  EXPECT_EQ(students[0].id, "s02");
  EXPECT_EQ(students[0].name, "Noether, Emmy");
  EXPECT_EQ(students[0].line, 3u);
  EXPECT_EQ(students[1].id, "s01");
  EXPECT_EQ(students[1].line, 5u);
  EXPECT_EQ(students[2].id, "x-3.b_");
  EXPECT_EQ(students[2].name, "");
}

TEST(Roster, BadRostersNameFileAndLine) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"name,student\nAda,s01\n", {"roster.csv:1:", "id"}},
      {"id,full name\ns01,Ada\n", {"roster.csv:1:", "name"}},
      {"id,name\ns01,Ada\ns02,Bob\nS01,Eve\n", {"roster.csv:4:", "'S01'", "line 2"}},
      {"id,name\ns01,Ada\n,Bob\n", {"roster.csv:3:", "empty"}},
      {"id,name\n../s01,Ada\n", {"roster.csv:2:", "'../s01'"}},
      {"id,name\na b,Ada\n", {"roster.csv:2:", "'a b'"}},
      {"id,name\n.hidden,Ada\n", {"roster.csv:2:", "'.'"}},
      {"id,name\n" + std::string(65, 'a') + ",Ada\n", {"roster.csv:2:", "64"}},
      {"id,name\ns01,Ada\ns02,B\xC3\x28ob\n", {"roster.csv:3:", "UTF-8"}},
      {"id,name\ns01,\"Ada\ns02,Bob\n", {"roster.csv:2:", "unterminated quote"}},
      {"id,name\ns01,\"Ada\" Lovelace\n", {"roster.csv:2:", "closing quote"}},
      {"id,name,email\ns01\n", {"roster.csv:2:", "no name", "column 2 of 3"}},
      {"id,name\ns01,\"Ada\nLovelace\"\n", {"roster.csv:2:", "'s01'", "line break"}},
      {"id,name\n", {"roster.csv:1:", "no students"}},
      {"", {"roster.csv:1:", "empty roster"}},
  };
  for (const auto& [text, parts] : cases) {
    const std::string message = rosterError(text);
    ASSERT_FALSE(message.empty()) << "accepted: " << text;
    for (const std::string& part : parts) EXPECT_NE(message.find(part), std::string::npos) << message << "\n(for: " << text << ")";
  }
}

// ---------------------------------------------------------------------------------------------
// The key of each variant, recomputed from the key file's numbers

own::V3 personalV3(const json& a) { return {a[0].get<double>(), a[1].get<double>(), a[2].get<double>()}; }
own::Q4 personalQ4(const json& a) { return {a[0].get<double>(), a[1].get<double>(), a[2].get<double>(), a[3].get<double>()}; }
own::M3 personalM9(const json& a) {
  std::vector<double> v;
  for (const auto& x : a) v.push_back(x.get<double>());
  return own::fromRows(v.data());
}

/// Checks the key values of one key-file exercise against the test's own arithmetic.
void expectOwnKey(const json& ex) {
  const std::string kind = ex.at("kind");
  SCOPED_TRACE(ex.dump());
  if (kind == "is-rotation") {  // eq. (1)-(2): RᵀR = I, then the sign of det R
    const own::M3 m = personalM9(ex["matrix"]);
    own::M3 identity{};
    for (int i = 0; i < 3; ++i) identity[static_cast<std::size_t>(i)][static_cast<std::size_t>(i)] = 1;
    const double off = own::maxDiff(own::mul(own::transpose(m), m), identity);
    ASSERT_TRUE(off < 1e-3 || off > 0.05) << "a matrix between orthogonal and not: " << off;
    EXPECT_EQ(ex["key"]["answer"], off > 0.05 ? "not-orthogonal" : own::det(m) > 0 ? "rotation" : "reflection");
    return;
  }
  const std::vector<double> key = ex.at("key").at("values").get<std::vector<double>>();
  if (kind == "axis-angle-to-euler") {  // the key's angles rebuild the axis-angle rotation (Rodrigues)
    const own::M3 want = own::rodrigues(personalV3(ex["axis"]), own::rad(ex["angle_deg"].get<double>()));
    const own::M3 got = own::euler(ex["sequence"], own::rad(key[0]), own::rad(key[1]), own::rad(key[2]));
    EXPECT_LT(own::maxDiff(got, want), 1e-9);
  } else if (kind == "euler-to-matrix") {
    const auto a = ex["angles_deg"];
    const own::M3 want = own::euler(ex["sequence"], own::rad(a[0].get<double>()), own::rad(a[1].get<double>()), own::rad(a[2].get<double>()));
    EXPECT_LT(own::maxDiff(own::fromRows(key.data()), want), 1e-9);
  } else if (kind == "matrix-to-head-pitch-roll") {  // eq. (7): E(h, p, r) = R_z(r) R_x(p) R_y(h)
    const own::M3 got = own::mul(own::mul(own::rz(own::rad(key[2])), own::rx(own::rad(key[1]))), own::ry(own::rad(key[0])));
    EXPECT_LT(own::maxDiff(got, personalM9(ex["matrix"])), 1e-6);
  } else if (kind == "basic-rotation") {
    const own::M3 want = own::basic(ex["axis"].get<std::string>()[0], own::rad(ex["angle_deg"].get<double>()));
    EXPECT_LT(own::maxDiff(own::fromRows(key.data()), want), 1e-9);
  } else if (kind == "axis-angle-to-quaternion") {  // eq. (34)
    const own::Q4 want = own::fromAxisAngle(personalV3(ex["axis"]), own::rad(ex["angle_deg"].get<double>()));
    EXPECT_LT(own::qMaxDiffUpToSign({key[0], key[1], key[2], key[3]}, want), 1e-9);
  } else if (kind == "rotate-vector") {  // eq. (35)-(37)
    const own::Q4 q = personalQ4(ex["q"]);
    const own::V3 want = own::rotate(own::qscale(1.0 / own::qnorm(q), q), personalV3(ex["vector"]));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(key[static_cast<std::size_t>(i)], want[static_cast<std::size_t>(i)], 1e-9);
  } else if (kind == "slerp") {  // eq. (40)
    const own::Q4 want = own::slerp(personalQ4(ex["from"]), personalQ4(ex["to"]), ex["t"].get<double>(), ex["shortest"].get<bool>());
    EXPECT_LT(own::qMaxDiffUpToSign({key[0], key[1], key[2], key[3]}, want), 1e-9);
  } else if (kind == "quaternion-algebra") {  // eq. (23)-(31)
    const own::Q4 q = personalQ4(ex["q"]);
    const std::string op = ex["operation"];
    std::vector<double> want;
    if (op == "product") {
      const own::Q4 r = own::hamilton(q, personalQ4(ex["p"]));
      want.assign(r.begin(), r.end());
    } else if (op == "conjugate") {
      const own::Q4 r = own::conj(q);
      want.assign(r.begin(), r.end());
    } else if (op == "norm") {
      want = {own::qnorm(q)};
    } else {
      const own::Q4 r = own::qscale(1.0 / (own::qnorm(q) * own::qnorm(q)), own::conj(q));
      want.assign(r.begin(), r.end());
    }
    ASSERT_EQ(key.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(key[i], want[i], 1e-12);
  } else if (kind == "compose") {  // eq. (38): first q1, then q2 is q2 q1
    const auto parse = [](const std::string& text) {
      double x = 0, y = 0, z = 0, angle_deg = 0;
      EXPECT_EQ(std::sscanf(text.c_str(), "axis-angle %lf,%lf,%lf %lf", &x, &y, &z, &angle_deg), 4) << text;
      return own::fromAxisAngle({x, y, z}, own::rad(angle_deg));
    };
    const own::Q4 want = own::hamilton(parse(ex["then"]), parse(ex["first"]));
    EXPECT_LT(own::qMaxDiffUpToSign({key[0], key[1], key[2], key[3]}, want), 1e-9);
  } else if (kind == "vector-onto-vector") {  // the key's rotation takes a onto b
    const own::V3 got = own::rotate({key[0], key[1], key[2], key[3]}, own::unit(personalV3(ex["from"])));
    const own::V3 want = own::unit(personalV3(ex["to"]));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[static_cast<std::size_t>(i)], want[static_cast<std::size_t>(i)], 1e-9);
  } else if (kind == "complete-basis") {  // (r, s, t) orthonormal and right-handed
    const own::V3 r = own::unit(personalV3(ex["axis"])), sv{key[0], key[1], key[2]}, tv{key[3], key[4], key[5]};
    EXPECT_NEAR(own::norm(sv), 1.0, 1e-9);
    EXPECT_NEAR(own::dot(r, sv), 0.0, 1e-9);
    const own::V3 t = own::cross(r, sv);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(tv[static_cast<std::size_t>(i)], t[static_cast<std::size_t>(i)], 1e-9);
  } else {
    ADD_FAILURE() << "no own computation for " << kind;
  }
}


ExerciseFile personalKeyFile(const std::vector<std::string>& ids, const VariantOptions& options) {
  ExerciseFile file{"personal", {}};
  for (const std::string& id : ids) {
    const auto own = personalExercises(options, id);
    file.exercises.insert(file.exercises.end(), own.begin(), own.end());
  }
  return file;
}

TEST(PersonalVariants, EveryStudentsKeyAgreesWithTheTestsOwnArithmetic) {
  std::vector<std::string> ids;
  for (int i = 0; i < 40; ++i) ids.push_back("s" + std::to_string(i));
  const json key = json::parse(keyJson(personalKeyFile(ids, {{}, 12, 11, false})));  // all twelve kinds
  ASSERT_EQ(key["exercises"].size(), ids.size() * 12);
  std::set<std::string> students;
  for (const json& ex : key["exercises"]) {
    students.insert(ex.at("student").get<std::string>());
    expectOwnKey(ex);
  }
  EXPECT_EQ(students.size(), ids.size());
}

TEST(PersonalVariants, ReproducibleAndDifferentPerStudentAndSeed) {
  const VariantOptions options{{}, 12, 5, false};
  const auto a = personalExercises(options, "ada"), a_again = personalExercises(options, "ada");
  EXPECT_EQ(exerciseFileJson({"", a}), exerciseFileJson({"", a_again}));
  // Another student or another seed: the same kinds and ids, other numbers in every exercise.
  const auto numbersOnly = [](std::vector<Exercise> list) {
    std::vector<std::string> out;
    for (Exercise& e : list) {
      e.student.clear();
      out.push_back(exerciseFileJson({"", {e}}));
    }
    return out;
  };
  for (const auto& other : {personalExercises(options, "bob"), personalExercises({{}, 12, 6, false}, "ada")}) {
    ASSERT_EQ(other.size(), a.size());
    const auto x = numbersOnly(a), y = numbersOnly(other);
    int same = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].kind(), other[i].kind());
      EXPECT_EQ(a[i].id, other[i].id);
      same += x[i] == y[i];
    }
    EXPECT_LE(same, 1) << "variants of different students (or seeds) should differ";
  }
  for (const Exercise& e : a) EXPECT_EQ(e.student, "ada");
}

// ---------------------------------------------------------------------------------------------
// Degenerate variants never drawn

/// Gimbal lock of an Euler sequence, from the matrix alone: cos β = ±1 (proper A-B-A) or
/// sin β = ±1 (Tait-Bryan A-B-C), read off the entry that holds it.
bool personalAtGimbalLock(const std::string& seq, const own::M3& R) {
  const auto index = [](char c) { return static_cast<std::size_t>(std::tolower(static_cast<unsigned char>(c)) - 'x'); };
  const std::size_t i = index(seq[0]), k = index(seq[2]);
  const bool intrinsic = std::isupper(static_cast<unsigned char>(seq[0])) != 0;
  const double entry = i == k ? R[i][i] : intrinsic ? R[i][k] : R[k][i];
  return std::abs(entry) > 1.0 - 1e-9;
}

TEST(PersonalVariants, NoGimbalLockNorAnswerATypicalMistakeAlsoGives) {
  const VariantOptions options{{}, 12, 3, false};
  int kind3_near = 0;
  for (int s = 0; s < 150; ++s) {
    for (const Exercise& e : personalExercises(options, "student-" + std::to_string(s))) {
      SCOPED_TRACE(exerciseFileJson({"", {e}}));
      switch (e.kind()) {
        case Kind::AxisAngleToEuler: {
          const auto& p = e.as<AxisAngleToEuler>();
          EXPECT_FALSE(personalAtGimbalLock(p.sequence.name(), own::rodrigues({p.axis.x, p.axis.y, p.axis.z}, p.angle_rad)));
          break;
        }
        case Kind::MatrixToHeadPitchRoll: {  // eq. (9): p = ±90° when R32 = ±1
          const double r32 = e.as<MatrixToHeadPitchRoll>().matrix[1][2];  // glm: [column][row]
          EXPECT_LT(std::abs(r32), 1.0 - 1e-9);
          kind3_near += std::abs(r32) > 0.98;
          break;
        }
        case Kind::BasicRotation: {  // R(180°) = R(180°)ᵀ: the transposed matrix would pass
          const double a = e.as<BasicRotation>().angle_rad;
          EXPECT_GT(own::maxDiff(own::rx(a), own::transpose(own::rx(a))), 0.01);
          break;
        }
        case Kind::AxisAngleToQuaternion: {  // a unit axis: "forgot to normalize" would pass
          const auto& p = e.as<AxisAngleToQuaternion>();
          EXPECT_GT(std::abs(own::norm({p.axis.x, p.axis.y, p.axis.z}) - 1.0), 0.01);
          break;
        }
        case Kind::Slerp: {  // t = 1/2: from the wrong end, and nlerp, give the right answer
          const auto& p = e.as<Slerp>();
          const own::Q4 a{p.from.w, p.from.x, p.from.y, p.from.z}, b{p.to.w, p.to.x, p.to.y, p.to.z};
          EXPECT_GT(own::qMaxDiffUpToSign(own::slerp(a, b, p.t, p.shortest), own::slerp(a, b, 1 - p.t, p.shortest)), 0.01);
          EXPECT_GT(own::qMaxDiffUpToSign(own::slerp(a, b, p.t, p.shortest), own::nlerp(a, b, p.t, p.shortest)), 0.002);
          break;
        }
        case Kind::CompleteBasis: {  // a unit axis: t = r × s without normalizing r would pass
          const Vec3 a = e.as<CompleteBasis>().axis;
          EXPECT_GT(std::abs(own::norm({a.x, a.y, a.z}) - 1.0), 0.01);
          break;
        }
        case Kind::Compose: {  // commuting rotations: the wrong order would pass
          const auto& p = e.as<Compose>();
          const Quaternion x = p.first.rotation().quaternion(), y = p.then.rotation().quaternion();
          const own::Q4 xy = own::hamilton({x.w, x.x, x.y, x.z}, {y.w, y.x, y.y, y.z});
          const own::Q4 yx = own::hamilton({y.w, y.x, y.y, y.z}, {x.w, x.x, x.y, x.z});
          EXPECT_GT(own::qMaxDiffUpToSign(xy, yx), 1e-4);
          break;
        }
        default: break;
      }
    }
  }
  EXPECT_GT(kind3_near, 0) << "near gimbal lock stays (only at gimbal lock is left out)";
  // Not vacuous: the plain generator does draw these cases.
  int raw_lock = 0, raw_half = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const double r32 = generate(Kind::MatrixToHeadPitchRoll, seed).as<MatrixToHeadPitchRoll>().matrix[1][2];
    raw_lock += std::abs(r32) > 1.0 - 1e-9;
    raw_half += generate(Kind::Slerp, seed).as<Slerp>().t == 0.5;
  }
  EXPECT_GT(raw_lock, 0);
  EXPECT_GT(raw_half, 0);
}

TEST(PersonalVariants, GimbalLockWhenAskedFor) {
  int locked = 0;
  for (int s = 0; s < 30; ++s)
    for (const Exercise& e : personalExercises({{Kind::MatrixToHeadPitchRoll}, 3, 1, true}, "s" + std::to_string(s)))
      locked += std::abs(e.as<MatrixToHeadPitchRoll>().matrix[1][2]) > 1.0 - 1e-9;
  EXPECT_GT(locked, 0);
}

TEST(PersonalVariants, DegeneracyNamesTheCase) {
  Exercise half_turn;
  half_turn.id = "half-turn";
  half_turn.parameters = BasicRotation{Axis::Z, own::pi};
  const auto why = degeneracy(half_turn, false);
  ASSERT_TRUE(why.has_value());
  EXPECT_NE(why->find("transposed"), std::string::npos) << *why;
  Exercise locked;
  locked.id = "locked";
  locked.parameters = MatrixToHeadPitchRoll{Rotation::fromEuler(EulerSequence::parse("yxz"), {0.3, own::pi / 2, 0.1}).matrix()};
  EXPECT_EQ(degeneracy(locked, false).value_or(""), "gimbal lock");
  half_turn.parameters = BasicRotation{Axis::Z, own::rad(40)};
  EXPECT_FALSE(degeneracy(half_turn, false).has_value());
  // Every mistaken answer of a good variant is one the checker marks wrong.
  for (const MistakenAnswer& m : typicalMistakeAnswers(half_turn)) EXPECT_FALSE(check(half_turn, m.answer).correct) << m.answer;
}

// ---------------------------------------------------------------------------------------------
// Grading against the student's own variant

TEST(PersonalGrading, EachRowAgainstItsOwnStudentsVariant) {
  const VariantOptions options{{}, 12, 9, false};
  const ExerciseFile file = parseExerciseFile(keyJson(personalKeyFile({"ada", "bob"}, options)), "key.json");
  ASSERT_EQ(file.exercises.size(), 24u);
  std::string csv = "student,exercise,answer\n";
  for (const Exercise& e : file.exercises) {
    if (e.student != "ada") continue;
    const std::string answer = solve(e).text.empty() ? "rotation" : solve(e).text;
    for (const char* who : {"ada", "bob"}) csv += std::string(who) + "," + e.id + ",\"" + answer + "\"\n";
  }
  csv += "carol,1,\"1, 2, 3\"\n";
  const ClassReport report = grade(file.exercises, parseAnswersCsv(csv));
  ASSERT_EQ(report.students.size(), 2u);
  EXPECT_EQ(report.exercises.size(), 12u);  // the variants gathered by id
  EXPECT_EQ(report.max_points, 12.0);
  const StudentResult& ada = report.students[0];
  const StudentResult& bob = report.students[1];
  EXPECT_EQ(ada.student, "ada");
  EXPECT_EQ(ada.correct, 12);
  EXPECT_EQ(ada.max_points, 12.0);
  // Ada's right answers, handed in by Bob, are checked against Bob's numbers. Only kind 11
  // (rotation / reflection / neither) can coincide: its answer is a word.
  int bob_correct_not_classification = 0;
  for (std::size_t i : bob.answers) {
    const GradedAnswer& g = report.answers[i];
    EXPECT_EQ(file.exercises[g.exercise_index].student, "bob");
    if (file.exercises[g.exercise_index].kind() != Kind::IsRotation) bob_correct_not_classification += g.verdict.correct;
  }
  EXPECT_EQ(bob_correct_not_classification, 0);
  ASSERT_EQ(report.problems.size(), 1u);
  EXPECT_NE(report.problems[0].message.find("'carol'"), std::string::npos) << report.problems[0].message;
  EXPECT_EQ(report.problems[0].line, 26u);
}

// Roster ids are unique ignoring case (they name the sheets): an answer signed "ADA" is Ada's.
TEST(PersonalGrading, AStudentIdMatchesIgnoringCaseAsInTheRoster) {
  const VariantOptions options{{}, 3, 9, false};
  const ExerciseFile file = parseExerciseFile(keyJson(personalKeyFile({"ada", "bob"}, options)), "key.json");
  std::string csv = "student,exercise,answer\n";
  for (const Exercise& e : file.exercises)
    if (e.student == "ada") csv += "ADA," + e.id + ",\"" + solve(e).text + "\"\n";
  const ClassReport report = grade(file.exercises, parseAnswersCsv(csv));
  EXPECT_TRUE(report.problems.empty()) << report.problems.front().message;
  ASSERT_EQ(report.students.size(), 1u);
  EXPECT_EQ(report.students[0].student, "ada");
  EXPECT_EQ(report.students[0].correct, 3);
}

TEST(PersonalGrading, KeyFileRules) {
  // Ids repeat per student, never within one; and either every exercise names its student or none.
  const std::string one = R"({"student": "ada", "id": "1", "kind": "basic-rotation", "axis": "x", "angle_deg": 30})";
  const std::string two = R"({"student": "bob", "id": "1", "kind": "basic-rotation", "axis": "x", "angle_deg": 40})";
  const std::string plain = R"({"id": "2", "kind": "basic-rotation", "axis": "x", "angle_deg": 40})";
  EXPECT_EQ(parseExerciseFile("{\"exercises\": [" + one + "," + two + "]}", "k.json").exercises.size(), 2u);
  EXPECT_THROW(parseExerciseFile("{\"exercises\": [" + one + "," + one + "]}", "k.json"), InputError);
  EXPECT_THROW(parseExerciseFile("{\"exercises\": [" + one + "," + plain + "]}", "k.json"), InputError);
  EXPECT_THROW(parseExerciseFile(R"({"exercises": [{"student": "", "kind": "basic-rotation", "axis": "x", "angle_deg": 4}]})", "k.json"),
               InputError);
}

}  // namespace personal_test
