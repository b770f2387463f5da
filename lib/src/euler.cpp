#include <rotlab/angle.hpp>
#include <rotlab/detail/arctan2.hpp>
#include <rotlab/euler.hpp>
#include <rotlab/matrix.hpp>
#include <rotlab/text_form.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace rotlab {

// ---------------------------------------------------------------------------------------------
// EulerSequence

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
  const auto letter = [&](Axis a) { return intrinsic_ ? static_cast<char>(axisLetter(a) - 'a' + 'A') : axisLetter(a); };
  const char letters[3] = {letter(axes_[0]), letter(axes_[1]), letter(axes_[2])};
  return std::string(letters, 3);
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

// atan2 results lie in [-pi, pi]; the ranges of docs/conventions.md take pi for -pi.
double halfOpen(double a) { return a == -kPi ? kPi : a; }

// a + pi wrapped into (-pi, pi] for a in (-pi, pi]: a - pi for a > 0, a + pi otherwise, rounded
// once and without a branch on a (a comparison with 0 becomes one, mispredicted on random
// angles): a - copysign(pi, a), where +0 gives -pi, and 0 < a < ulp(pi)/2 rounds a - pi to
// -pi, both of which halfOpen takes for pi.
double oppositeAngle(double a) { return halfOpen(a - std::copysign(kPi, a)); }

// Finishes an extraction: puts the angles into the ranges of docs/conventions.md, adds the other branch,
// and the free combination at gimbal lock.
inline EulerSolution finish(const EulerSequence& seq, EulerAnglesRad a, bool lock, double distance_rad) {
  EulerSolution s{seq, {}, std::nullopt, lock, 0, distance_rad};
  a[0] = halfOpen(a[0]);
  a[2] = halfOpen(a[2]);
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
    // pi - b wrapped for b in [-pi/2, pi/2] is copysign(pi, b) - b, rounded once, no branch.
    EulerAnglesRad alt{oppositeAngle(a[0]), seq.isTaitBryan() ? halfOpen(std::copysign(kPi, a[1]) - a[1]) : -a[1],
                       oppositeAngle(a[2])};
    s.alternative_rad = alt;
  }
  return s;
}

}  // namespace

namespace {

// Entries far beyond a rotation's [-1, 1] (or not finite) leave the fast path: a product of
// two entries must not overflow.
double largestEntry(const Mat3& r) {
  double largest = 0.0;
  for (int col = 0; col < 3; ++col)
    for (int row = 0; row < 3; ++row) largest = std::max(largest, std::abs(r[col][row]));
  return largest;  // NaN entries compare false: caught by the finiteness check of the caller
}

bool allFinite(const Mat3& r) {
  for (int col = 0; col < 3; ++col)
    for (int row = 0; row < 3; ++row)
      if (!std::isfinite(r[col][row])) return false;
  return true;
}

}  // namespace

EulerSolution matrixToEuler(const Mat3& r_in, const EulerSequence& seq, double gimbal_tolerance_rad) {
  const double largest = largestEntry(r_in);
  if (!(largest < 0x1p500) || !allFinite(r_in)) [[unlikely]] {
    if (!allFinite(r_in)) throw InputError("matrix has a NaN or infinite entry");
    // Every angle is the atan2 of a ratio: scaling the matrix changes none of them.
    return matrixToEuler(r_in * (1.0 / largest), seq, gimbal_tolerance_rad);
  }
  const Mat3& r = r_in;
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

  // The middle angle from atan2 against the hypotenuse (never arcsin or arccos, cf. eq. (9)), so
  // rounding cannot push it past its range; alpha from the two entries of its column; gamma from
  // the row of R_p(alpha)^T R', with (sin, cos) of alpha unnormalized as the same two entries,
  // turned by alpha's rounding error: gamma absorbs that rounding (as GLM's and Eigen's gamma do
  // through sin and cos of the rounded alpha), which keeps the rebuilt rotation accurate near lock.
  double alpha = 0.0, beta = 0.0, gamma = 0.0, distance = 0.0;
  if (!proper) {
    // R' = Rx(a) Ry(b) Rz(c): R'13 = sin b, R'11 = cos b cos c, R'12 = -cos b sin c,
    // R'23 = -sin a cos b, R'33 = cos a cos b, and the middle row of Rx(a)^T R' = Ry(b) Rz(c) is
    // (sin c, cos c, 0) = cos a (R'21, R'22) + sin a (R'31, R'32).
    beta = detail::arctan2(e(0, 2), std::sqrt(e(0, 0) * e(0, 0) + e(0, 1) * e(0, 1)));
    distance = kPi / 2.0 - std::abs(beta);
    const double sa0 = -e(1, 2), ca0 = e(2, 2);  // cos b (sin a, cos a)
    const detail::ArctanParts a = detail::arctan2Parts(sa0, ca0);
    alpha = a.angle_rad;
    // (sin, cos) of the rounded alpha = alpha - residual, so that gamma absorbs that rounding.
    const double sa = sa0 - a.residual_rad * ca0, ca = ca0 + a.residual_rad * sa0;
    gamma = detail::arctan2(ca * e(1, 0) + sa * e(2, 0), ca * e(1, 1) + sa * e(2, 1));
  } else {
    // R' = Rx(a) Ry(b) Rx(c): R'11 = cos b, R'12 = sin b sin c, R'13 = sin b cos c,
    // R'21 = sin a sin b, R'31 = -cos a sin b, and the middle row of Rx(a)^T R' = Ry(b) Rx(c) is
    // (0, cos c, -sin c) = cos a (R'21, R'22, R'23) + sin a (R'31, R'32, R'33).
    // An odd relabelling negates beta: take the branch with beta' = eps * beta in the
    // relabelled frame (eps enters sin a, cos a), so that the final beta lies in [0, pi].
    beta = detail::arctan2(std::sqrt(e(0, 1) * e(0, 1) + e(0, 2) * e(0, 2)), e(0, 0));  // in [0, pi]
    distance = std::min(beta, kPi - beta);
    const double sa0 = eps * e(1, 0), ca0 = -eps * e(2, 0);  // |sin b| (sin a, cos a)
    const detail::ArctanParts a = detail::arctan2Parts(sa0, ca0);
    alpha = a.angle_rad;
    const double sa = sa0 - a.residual_rad * ca0, ca = ca0 + a.residual_rad * sa0;
    gamma = detail::arctan2(-(ca * e(1, 2) + sa * e(2, 2)), ca * e(1, 1) + sa * e(2, 1));
  }
  const bool lock = distance <= gimbal_tolerance_rad;
  if (lock) [[unlikely]] {
    // Only a sum or difference of the outer angles is determined; it comes from entries that
    // carry no small factor near the lock. The user's third angle is set to 0.
    alpha = gamma = 0.0;
    double combination = 0.0;
    bool plus = true;
    if (!proper) {
      // R'32 + R'21 = (1 + sin b) sin(a + c),  R'22 - R'31 = (1 + sin b) cos(a + c),
      // R'32 - R'21 = (1 - sin b) sin(a - c),  R'22 + R'31 = (1 - sin b) cos(a - c).
      plus = beta >= 0.0;
      combination = plus ? std::atan2(e(2, 1) + e(1, 0), e(1, 1) - e(2, 0)) : std::atan2(e(2, 1) - e(1, 0), e(1, 1) + e(2, 0));
    } else {
      // R'32 - R'23 = (1 + cos b) sin(a + c),  R'22 + R'33 = (1 + cos b) cos(a + c),
      // R'32 + R'23 = (1 - cos b) sin(a - c),  R'22 - R'33 = (1 - cos b) cos(a - c).
      plus = beta < kPi / 2.0;
      combination = plus ? std::atan2(e(2, 1) - e(1, 2), e(1, 1) + e(2, 2)) : std::atan2(e(2, 1) + e(1, 2), e(1, 1) - e(2, 2));
    }
    if (zero_alpha_at_lock) gamma = plus ? combination : -combination;
    else alpha = combination;
  }
  // Undo the relabelling.
  alpha *= eps;
  if (!proper) beta *= eps;  // proper: beta is already the final one
  gamma *= eps;
  EulerAnglesRad angles = seq.isIntrinsic() ? EulerAnglesRad{alpha, beta, gamma} : EulerAnglesRad{gamma, beta, alpha};
  return finish(seq, angles, lock, distance);
}

EulerSolution quaternionToEuler(const Quaternion& q_in, const EulerSequence& seq, double gimbal_tolerance_rad) {
  // Every angle below is the atan2 of a ratio of two forms of equal degree in q: the scale of q
  // does not matter, so q is not normalized; it only has to be finite and far from 0 and the
  // double range, which one comparison of |q|^2 checks.
  const double n2 = q_in.squaredNorm();
  if (!(n2 > 0x1p-900 && n2 < 0x1p900)) [[unlikely]]
    return quaternionToEuler(q_in.normalized(), seq, gimbal_tolerance_rad);  // throws for 0, NaN, inf
  const Quaternion& q = q_in;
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
  double t2 = 2.0 * detail::arctan2(std::sqrt(c * c + d * d), std::sqrt(a * a + b * b));
  const double distance = std::min(t2, kPi - t2);
  const bool lock = distance <= gimbal_tolerance_rad;
  // With half_sum = atan2(b, a) = (t1 + t3)/2 and half_diff = atan2(d, c) = (t3 - t1)/2, the
  // outer angles are the arguments of (a + ib)(c - id) and (a + ib)(c + id): one atan2 each,
  // already in [-pi, pi] (no sum of two rounded angles to wrap).
  // t3 absorbs t1's rounding e1 in proportion to cos t2: a change d1 of t1 moves the rotation by
  // d1 cos t2 about t3's axis (and d1 sin t2 across it), so t3 + cos(t2) e1 cancels the first.
  const double ab2 = a * a + b * b, cd2 = c * c + d * d;
  const detail::ArctanParts p1 = detail::arctan2Parts(b * c - a * d, a * c + b * d);
  double t1 = p1.angle_rad;
  const double cos_t2 = (ab2 - cd2) / (ab2 + cd2);
  const double s3 = b * c + a * d, c3 = a * c - b * d;
  const double e = cos_t2 * p1.residual_rad;  // turn (c3, s3) by e
  double t3 = detail::arctan2(s3 + e * c3, c3 - e * s3);
  if (lock) [[unlikely]] {
    // Only t1 + t3 = 2 atan2(b, a) (near 0) or t3 - t1 = 2 atan2(d, c) (near pi) is determined,
    // taken as the argument of (a + ib)^2 or (c + id)^2. The user's third angle is t3 for an
    // extrinsic sequence and t1 for an intrinsic one: set it to 0.
    const bool near_zero = t2 < kPi / 2.0;
    const double free = near_zero ? std::atan2(2.0 * a * b, a * a - b * b) : std::atan2(2.0 * c * d, c * c - d * d);
    if (seq.isExtrinsic()) {
      t3 = 0.0;
      t1 = near_zero ? free : -free;
    } else {
      t1 = 0.0;
      t3 = free;
    }
  }
  if (!proper) {
    t3 *= sign;
    t2 -= kPi / 2.0;
  }
  EulerAnglesRad angles = seq.isExtrinsic() ? EulerAnglesRad{t1, t2, t3} : EulerAnglesRad{t3, t2, t1};
  return finish(seq, angles, lock, distance);
}

std::optional<EulerSolution> otherReading(const EulerSolution& s) {
  if (s.gimbal_lock) return std::nullopt;
  const auto reversed = [](const EulerAnglesRad& a) { return EulerAnglesRad{a[2], a[1], a[0]}; };
  EulerSolution other = s;
  other.sequence = s.sequence.reversedKind();
  other.angles_rad = reversed(s.angles_rad);
  if (s.alternative_rad) other.alternative_rad = reversed(*s.alternative_rad);
  return other;
}

std::string EulerSolution::freeCombinationText(int digits) const {
  if (!gimbal_lock) return {};
  return std::string("alpha ") + (free_combination_sign > 0 ? "+" : "-") + " gamma = " +
         formatNumberFixed(radToDeg(angles_rad[0]), digits) + " deg";
}

}  // namespace rotlab
