#include <rotlab/angle.hpp>
#include <rotlab/euler.hpp>
#include <rotlab/matrix.hpp>
#include <rotlab/text_form.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace rotlab {

// ---------------------------------------------------------------------------------------------
// EulerSequence

EulerSequence::EulerSequence(std::array<Axis, 3> axes, bool intrinsic) : axes_(axes), intrinsic_(intrinsic) {}

EulerSequence EulerSequence::parse(std::string_view name) {
  const auto fail = [&](const std::string& why) -> EulerSequence {
    throw InputError("unknown Euler sequence '" + std::string(name) + "': " + why +
                     "; expected three letters of x, y, z with no two neighbours equal, UPPERCASE for "
                     "intrinsic (e.g. ZXZ, XYZ) or lowercase for extrinsic (e.g. zxz, xyz)");
  };
  if (name.size() != 3) return fail("it has " + std::to_string(name.size()) + " letters");
  const bool upper = name[0] >= 'X' && name[0] <= 'Z';
  std::array<Axis, 3> axes{};
  for (std::size_t i = 0; i < 3; ++i) {
    const char c = name[i];
    if (upper && c >= 'X' && c <= 'Z')
      axes[i] = static_cast<Axis>(c - 'X');
    else if (!upper && c >= 'x' && c <= 'z')
      axes[i] = static_cast<Axis>(c - 'x');
    else
      return fail(std::string("letter '") + c + "' is not " + (upper ? "X, Y or Z (mixed case?)" : "x, y or z"));
  }
  if (axes[0] == axes[1] || axes[1] == axes[2]) return fail("two neighbouring axes are equal");
  return EulerSequence(axes, upper);
}

EulerSequence EulerSequence::intrinsic(Axis first, Axis second, Axis third) {
  if (first == second || second == third) throw InputError("Euler sequence with two equal neighbouring axes");
  return EulerSequence({first, second, third}, true);
}

EulerSequence EulerSequence::extrinsic(Axis first, Axis second, Axis third) {
  if (first == second || second == third) throw InputError("Euler sequence with two equal neighbouring axes");
  return EulerSequence({first, second, third}, false);
}

const std::vector<EulerSequence>& EulerSequence::all() {
  static const std::vector<EulerSequence> sequences = [] {
    std::vector<EulerSequence> v;
    const char* names[] = {"zxz", "xyx", "yzy", "zyz", "xzx", "yxy", "xyz", "yzx", "zxy", "xzy", "zyx", "yxz"};
    for (bool intrinsic : {true, false})
      for (const char* n : names) {
        std::string s(n);
        if (intrinsic)
          for (char& c : s) c = static_cast<char>(c - 'a' + 'A');
        v.push_back(parse(s));
      }
    return v;
  }();
  return sequences;
}

std::string EulerSequence::name() const {
  std::string s;
  for (Axis a : axes_) s += intrinsic_ ? static_cast<char>(axisLetter(a) - 'a' + 'A') : axisLetter(a);
  return s;
}

std::string EulerSequence::description() const {
  std::string s;
  if (intrinsic_) {
    s = "intrinsic ";
    const char* primes[] = {"", "'", "''"};
    for (std::size_t i = 0; i < 3; ++i) {
      if (i) s += '-';
      s += static_cast<char>(axisLetter(axes_[i]) - 'a' + 'A');
      s += primes[i];
    }
  } else {
    s = "extrinsic ";
    for (std::size_t i = 0; i < 3; ++i) {
      if (i) s += '-';
      s += axisLetter(axes_[i]);
    }
    s += " (fixed axes)";
  }
  return s;
}

EulerSequence EulerSequence::reversedKind() const { return EulerSequence({axes_[2], axes_[1], axes_[0]}, !intrinsic_); }

std::array<double, 2> EulerSequence::singularMiddleAnglesRad() const {
  if (isProperEuler()) return {0.0, kPi};
  return {-kPi / 2.0, kPi / 2.0};
}

// ---------------------------------------------------------------------------------------------
// Composition

namespace {

// The axes (p, q, r) and angles of the intrinsic reading R = R_p(alpha) R_q(beta) R_r(gamma).
// Intrinsic ABC (a, b, c) is that directly; extrinsic abc (a, b, c) is R_c(c) R_b(b) R_a(a),
// i.e. the intrinsic reading (c, b, a) with the angles reversed.
struct IntrinsicReading {
  std::array<int, 3> axes;
  EulerAnglesRad angles;
};

IntrinsicReading intrinsicReading(const EulerSequence& seq, const EulerAnglesRad& a) {
  const std::array<int, 3> axes = {static_cast<int>(seq.axis(0)), static_cast<int>(seq.axis(1)),
                                   static_cast<int>(seq.axis(2))};
  if (seq.isIntrinsic()) return {axes, a};
  return {{axes[2], axes[1], axes[0]}, {a[2], a[1], a[0]}};
}

void checkFinite(const EulerAnglesRad& a) {
  for (double v : a)
    if (!std::isfinite(v)) throw InputError("Euler angle is NaN or infinite");
}

// Parity of the permutation (p, q, r) of (0, 1, 2): +1 cyclic, -1 anticyclic.
int parity(int p, int q, int r) { return ((q - p + 3) % 3 == 1 && (r - q + 3) % 3 == 1) ? 1 : -1; }

}  // namespace

Mat3 eulerToMatrix(const EulerSequence& seq, const EulerAnglesRad& angles_rad) {
  checkFinite(angles_rad);
  const IntrinsicReading r = intrinsicReading(seq, angles_rad);
  return basicRotation(static_cast<Axis>(r.axes[0]), r.angles[0]) *
         basicRotation(static_cast<Axis>(r.axes[1]), r.angles[1]) *
         basicRotation(static_cast<Axis>(r.axes[2]), r.angles[2]);
}

Quaternion eulerToQuaternion(const EulerSequence& seq, const EulerAnglesRad& angles_rad) {
  checkFinite(angles_rad);
  const IntrinsicReading r = intrinsicReading(seq, angles_rad);
  Quaternion q = Quaternion::identity();
  for (int i = 0; i < 3; ++i) {
    const double half = 0.5 * r.angles[static_cast<std::size_t>(i)];
    Quaternion b{std::cos(half), 0.0, 0.0, 0.0};
    const double s = std::sin(half);
    if (r.axes[static_cast<std::size_t>(i)] == 0) b.x = s;
    else if (r.axes[static_cast<std::size_t>(i)] == 1) b.y = s;
    else b.z = s;
    q = q * b;
  }
  return q.canonical();
}

// ---------------------------------------------------------------------------------------------
// Extraction

namespace {

// Finishes an extraction: wraps into the ranges of docs/conventions.md, adds the other branch,
// and the free combination at gimbal lock.
EulerSolution finish(const EulerSequence& seq, EulerAnglesRad a, bool lock, double distance_rad) {
  EulerSolution s{seq, {}, std::nullopt, lock, 0, distance_rad};
  a[0] = wrapToPi(a[0]);
  a[2] = wrapToPi(a[2]);
  if (seq.isTaitBryan()) {
    a[1] = std::clamp(a[1], -kPi / 2.0, kPi / 2.0);
  } else {
    a[1] = std::clamp(a[1], 0.0, kPi);
  }
  s.angles_rad = a;
  if (lock) {
    // Which combination is free: proper Euler alpha + gamma at beta = 0, alpha - gamma at pi;
    // Tait-Bryan alpha +- gamma depending on the sign of beta and the parity of the axes of
    // the intrinsic reading (an extrinsic sequence reads as its reverse).
    if (seq.isProperEuler()) {
      s.free_combination_sign = a[1] < kPi / 2.0 ? 1 : -1;
    } else {
      const IntrinsicReading r = intrinsicReading(seq, a);
      const int eps = parity(r.axes[0], r.axes[1], r.axes[2]);
      s.free_combination_sign = eps * (a[1] > 0.0 ? 1 : -1);
    }
  } else {
    // The other branch: (a + pi, pi - b, c + pi) for Tait-Bryan, (a + pi, -b, c + pi) for
    // proper Euler; both rebuild the same rotation.
    EulerAnglesRad alt{wrapToPi(a[0] + kPi), seq.isTaitBryan() ? wrapToPi(kPi - a[1]) : -a[1], wrapToPi(a[2] + kPi)};
    s.alternative_rad = alt;
  }
  return s;
}

}  // namespace

EulerSolution matrixToEuler(const Mat3& r, const EulerSequence& seq, double gimbal_tolerance_rad) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!std::isfinite(at(r, i, j))) throw InputError("matrix has a NaN or infinite entry");
  // Work in the intrinsic reading R = R_p(alpha) R_q(beta) R_x(gamma), x = r (Tait-Bryan) or p.
  const IntrinsicReading reading = intrinsicReading(seq, {0, 0, 0});
  const int p = reading.axes[0], q = reading.axes[1];
  const bool proper = seq.isProperEuler();
  const int third = 3 - p - q;
  const int eps = parity(p, q, third);
  // Relabel the axes so that (p, q, third) becomes (x, y, z): R' = P^T R P. An odd relabelling
  // is improper and negates every angle (P^T R_u(t) P = R_{P^T u}(det(P) t)).
  const int perm[3] = {p, q, third};
  const auto e = [&](int i, int j) { return at(r, perm[i], perm[j]); };
  // The user's third angle is set to 0 at gimbal lock: for an extrinsic sequence that is
  // alpha of the intrinsic reading, for an intrinsic one gamma.
  const bool zero_alpha_at_lock = seq.isExtrinsic();

  double alpha = 0.0, beta = 0.0, gamma = 0.0, distance = 0.0;
  bool lock = false;
  if (!proper) {
    // R' = Rx(a) Ry(b) Rz(c): R'13 = sin b, R'11 = cos b cos c, R'12 = -cos b sin c,
    // R'23 = -sin a cos b, R'33 = cos a cos b. The middle angle from atan2 against the
    // hypotenuse (never arcsin, cf. eq. (9)), so rounding cannot push it past +-pi/2.
    const double cos_b = std::hypot(e(0, 0), e(0, 1));
    beta = std::atan2(e(0, 2), cos_b);
    distance = kPi / 2.0 - std::abs(beta);
    // Exact sum and difference of the outer angles (no small factor near the lock):
    // R'32 + R'21 = (1 + sin b) sin(a + c),  R'22 - R'31 = (1 + sin b) cos(a + c),
    // R'32 - R'21 = (1 - sin b) sin(a - c),  R'22 + R'31 = (1 - sin b) cos(a - c).
    // Only the well-conditioned one of the two is evaluated.
    const bool upper = beta >= 0.0;
    const double sum = upper ? std::atan2(e(2, 1) + e(1, 0), e(1, 1) - e(2, 0)) : 0.0;
    const double diff = upper ? 0.0 : std::atan2(e(2, 1) - e(1, 0), e(1, 1) + e(2, 0));
    lock = distance <= gimbal_tolerance_rad;
    if (lock) {
      if (zero_alpha_at_lock) gamma = upper ? sum : -diff;
      else alpha = upper ? sum : diff;
    } else {
      alpha = std::atan2(-e(1, 2), e(2, 2));
      gamma = upper ? sum - alpha : alpha - diff;
    }
  } else {
    // R' = Rx(a) Ry(b) Rx(c): R'11 = cos b, R'12 = sin b sin c, R'13 = sin b cos c,
    // R'21 = sin a sin b, R'31 = -cos a sin b.
    const double sin_b = std::hypot(e(0, 1), e(0, 2));
    beta = std::atan2(sin_b, e(0, 0));  // in [0, pi]
    distance = std::min(beta, kPi - beta);
    // R'32 - R'23 = (1 + cos b) sin(a + c),  R'22 + R'33 = (1 + cos b) cos(a + c),
    // R'32 + R'23 = (1 - cos b) sin(a - c),  R'22 - R'33 = (1 - cos b) cos(a - c).
    const bool near_zero = beta < kPi / 2.0;  // which of the two is well conditioned
    const double sum = near_zero ? std::atan2(e(2, 1) - e(1, 2), e(1, 1) + e(2, 2)) : 0.0;
    const double diff = near_zero ? 0.0 : std::atan2(e(2, 1) + e(1, 2), e(1, 1) - e(2, 2));
    lock = distance <= gimbal_tolerance_rad;
    // An odd relabelling negates beta: take the branch with beta' = eps * beta in the
    // relabelled frame (the sign eps enters alpha' below), so that the final beta = beta
    // lies in [0, pi].
    if (lock) {
      if (zero_alpha_at_lock) gamma = near_zero ? sum : -diff;
      else alpha = near_zero ? sum : diff;
    } else {
      alpha = std::atan2(eps * e(1, 0), -eps * e(2, 0));
      gamma = near_zero ? sum - alpha : alpha - diff;
    }
  }
  // Undo the relabelling.
  alpha *= eps;
  if (!proper) beta *= eps;  // proper: beta is already the final one
  gamma *= eps;
  EulerAnglesRad angles = seq.isIntrinsic() ? EulerAnglesRad{alpha, beta, gamma} : EulerAnglesRad{gamma, beta, alpha};
  return finish(seq, angles, lock, distance);
}

EulerSolution quaternionToEuler(const Quaternion& q_in, const EulerSequence& seq, double gimbal_tolerance_rad) {
  const Quaternion q = q_in.normalized();
  // Bernardes & Viollet (2022), in the extrinsic reading R = R_k(t3) R_j(t2) R_i(t1): an
  // intrinsic ABC (a, b, c) is the extrinsic cba (c, b, a).
  int i = static_cast<int>(seq.axis(0)), j = static_cast<int>(seq.axis(1)), k = static_cast<int>(seq.axis(2));
  if (seq.isIntrinsic()) std::swap(i, k);
  const bool proper = i == k;
  if (proper) k = 3 - i - j;
  const int sign = parity(i, j, k);
  const double v[3] = {q.x, q.y, q.z};
  double a, b, c, d;
  if (proper) {
    a = q.w;
    b = v[i];
    c = v[j];
    d = v[k] * sign;
  } else {
    // A Tait-Bryan sequence is turned into a proper one by a quarter turn about j.
    a = q.w - v[j];
    b = v[i] + v[k] * sign;
    c = v[j] + q.w;
    d = v[k] * sign - v[i];
  }
  // Middle angle of the proper form, in [0, pi], from atan2 of two norms (never acos).
  // (a, b, c, d come from a unit quaternion, |.| <= 2: plain sqrt cannot overflow.)
  double t2 = 2.0 * std::atan2(std::sqrt(c * c + d * d), std::sqrt(a * a + b * b));
  const double half_sum = std::atan2(b, a);   // (t1 + t3) / 2
  const double half_diff = std::atan2(d, c);  // (t3 - t1) / 2
  const double distance = std::min(t2, kPi - t2);
  const bool lock = distance <= gimbal_tolerance_rad;
  double t1, t3;
  if (!lock) {
    t1 = half_sum - half_diff;
    t3 = half_sum + half_diff;
  } else {
    const bool near_zero = t2 < kPi / 2.0;
    // Only t1 + t3 (near 0) or t3 - t1 (near pi) is determined. The user's third angle is
    // t3 for an extrinsic sequence and t1 for an intrinsic one: set it to 0.
    if (seq.isExtrinsic()) {
      t3 = 0.0;
      t1 = near_zero ? 2.0 * half_sum : -2.0 * half_diff;
    } else {
      t1 = 0.0;
      t3 = near_zero ? 2.0 * half_sum : 2.0 * half_diff;
    }
  }
  if (!proper) {
    t3 *= sign;
    t2 -= kPi / 2.0;
  }
  EulerAnglesRad angles = seq.isExtrinsic() ? EulerAnglesRad{t1, t2, t3} : EulerAnglesRad{t3, t2, t1};
  return finish(seq, angles, lock, distance);
}

std::string EulerSolution::freeCombinationText(int digits) const {
  if (!gimbal_lock) return {};
  return std::string("alpha ") + (free_combination_sign > 0 ? "+" : "-") + " gamma = " +
         formatNumberFixed(radToDeg(angles_rad[0]), digits) + " deg";
}

}  // namespace rotlab
