#pragma once
// The HTTP routes of `rotlab serve` on a cpp-httplib server: the API (see classroom.hpp), the
// pages from the embedded web/ table, the security headers on every response, and every error
// (also httplib's own 400/413) as JSON {"error": "..."}.

#include <cstddef>

namespace httplib {
class Server;
}

namespace rotlab::serve {

class Classroom;

inline constexpr std::size_t kBodyMaxBytes = 64 * 1024;

/// The headers every response carries: Content-Security-Policy (no inline script or style),
/// X-Content-Type-Options: nosniff, Referrer-Policy: no-referrer (the teacher's URL holds its token).
void installRoutes(httplib::Server& server, Classroom& classroom);

}  // namespace rotlab::serve
