// The HTTP routes: see routes.hpp.
#include "routes.hpp"

#include "classroom.hpp"
#include "static_files.hpp"

#include <httplib.h>

#include <array>
#include <cstdio>
#include <exception>

namespace rotlab::serve {
namespace {

constexpr const char* kJson = "application/json";

void sendError(httplib::Response& res, int status, const std::string& message) {
  res.status = status;
  if (!res.has_header("Cache-Control")) res.set_header("Cache-Control", "no-store");
  res.set_content(nlohmann::json({{"error", message}}).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), kJson);
}

std::optional<std::string> bearerOf(const httplib::Request& req) {
  if (!req.has_header("Authorization")) return std::nullopt;
  const std::string header = req.get_header_value("Authorization");
  const auto token = bearerToken(header);
  return token ? std::optional<std::string>(*token) : std::nullopt;
}

std::optional<std::string_view> optionalView(const std::optional<std::string>& text) {
  return text ? std::optional<std::string_view>(*text) : std::nullopt;
}

/// Runs `body` (returning the JSON text of a 200) and maps RequestError to its status.
template <typename Body>
void api(httplib::Response& res, Body&& body, int status = 200) {
  try {
    res.set_header("Cache-Control", "no-store");
    res.set_content(body(), kJson);
    res.status = status;
  } catch (const RequestError& e) {
    sendError(res, e.status(), e.what());
  }
}

Classroom::Caller studentCaller(const Classroom& classroom, const httplib::Request& req) {
  const Classroom::Caller caller = classroom.authenticate(optionalView(bearerOf(req)));
  if (caller.teacher) throw RequestError(403, "this is a student route; the teacher's token is not a student's");
  return caller;
}

void requireTeacher(const Classroom& classroom, const httplib::Request& req) {
  if (!classroom.authenticate(optionalView(bearerOf(req))).teacher) throw RequestError(403, "this is a teacher route; a student's token is not the teacher's");
}

void sendFile(httplib::Response& res, std::string_view name) {
  const EmbeddedFile* file = findEmbeddedFile(name);
  if (!file) return sendError(res, 404, "no such file");
  res.set_header("Cache-Control", "no-cache");
  res.set_content(file->bytes.data(), file->bytes.size(), std::string(contentTypeOf(name)).c_str());
}

const char* reasonOf(int status) {
  switch (status) {
    case 400: return "malformed request";
    case 404: return "no such route";
    case 405: return "method not allowed";
    case 413: return "the body is larger than 64 KiB";
    case 414: return "the request line is too long";
    case 416: return "range not satisfiable";
    case 431: return "the request headers are too large";
    default: return status >= 500 ? "internal error" : "request refused";
  }
}

struct RouteMethods {
  const char* path;
  const char* allowed;
};
// Every fixed route and its method, for 405 with Allow.
constexpr std::array<RouteMethods, 9> kRoutes = {{{"/", "GET"},
                                                  {"/teacher", "GET"},
                                                  {"/api/join", "POST"},
                                                  {"/api/exercises", "GET"},
                                                  {"/api/answers", "GET, POST"},
                                                  {"/api/teacher/info", "GET"},
                                                  {"/api/teacher/answers", "GET"},
                                                  {"/api/teacher/summary", "GET"},
                                                  {"/api/teacher/grades.csv", "GET"}}};

}  // namespace

void installRoutes(httplib::Server& server, Classroom& classroom) {
  server.set_default_headers({{"Content-Security-Policy",
                               "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data:; "
                               "object-src 'none'; base-uri 'none'; frame-ancestors 'none'"},
                              {"X-Content-Type-Options", "nosniff"},
                              {"Referrer-Policy", "no-referrer"}});
  server.set_payload_max_length(kBodyMaxBytes);
  // Statuses httplib sets itself (400 malformed request, 413, 404 of no route) get a JSON body.
  server.set_error_handler(httplib::Server::HandlerWithResponse([](const httplib::Request&, httplib::Response& res) {
    if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
    sendError(res, res.status, reasonOf(res.status));
    return httplib::Server::HandlerResponse::Handled;
  }));
  server.set_exception_handler([](const httplib::Request& req, httplib::Response& res, std::exception_ptr ep) {
    std::string what = "unknown";
    try {
      std::rethrow_exception(ep);
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    std::fprintf(stderr, "rotlab serve: %s %s: %s\n", req.method.c_str(), req.path.c_str(), what.c_str());
    sendError(res, 500, "internal error (the server's output names it)");  // no internals to clients
  });
  server.set_pre_routing_handler([](const httplib::Request& req, httplib::Response& res) {
    for (const auto& route : kRoutes) {
      if (req.path != route.path) continue;
      const std::string allowed = route.allowed;
      const std::string method = req.method == "HEAD" ? "GET" : req.method;
      if (allowed.find(method) != std::string::npos) return httplib::Server::HandlerResponse::Unhandled;
      res.set_header("Allow", allowed);
      sendError(res, 405, req.method + " is not allowed here (allowed: " + allowed + ")");
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });

  server.Get("/", [](const httplib::Request&, httplib::Response& res) { sendFile(res, "index.html"); });
  server.Get("/teacher", [](const httplib::Request&, httplib::Response& res) { sendFile(res, "teacher.html"); });
  server.Get(R"(/static/(.+))", [](const httplib::Request& req, httplib::Response& res) { sendFile(res, req.matches[1].str()); });

  server.Post("/api/join", [&](const httplib::Request& req, httplib::Response& res) {
    api(res, [&] { return classroom.join(req.body); }, 201);
  });
  server.Get("/api/exercises", [&](const httplib::Request& req, httplib::Response& res) {
    api(res, [&] {
      studentCaller(classroom, req);
      return classroom.exercisesJson();
    });
  });
  server.Post("/api/answers", [&](const httplib::Request& req, httplib::Response& res) {
    api(res, [&] { return classroom.answer(studentCaller(classroom, req).student, req.body); });
  });
  server.Get("/api/answers", [&](const httplib::Request& req, httplib::Response& res) {
    api(res, [&] { return classroom.studentAnswers(studentCaller(classroom, req).student); });
  });
  server.Get("/api/teacher/info", [&](const httplib::Request& req, httplib::Response& res) {
    api(res, [&] {
      requireTeacher(classroom, req);
      return classroom.teacherInfo();
    });
  });
  server.Get("/api/teacher/answers", [&](const httplib::Request& req, httplib::Response& res) {
    api(res, [&] {
      requireTeacher(classroom, req);
      return classroom.teacherFeed(parseAfterSeq(req.has_param("after") ? req.get_param_value("after") : ""));
    });
  });
  server.Get("/api/teacher/summary", [&](const httplib::Request& req, httplib::Response& res) {
    try {
      requireTeacher(classroom, req);
      const auto summary = classroom.summary();
      res.set_header("ETag", summary->etag);
      res.set_header("Cache-Control", "no-cache");
      if (req.has_header("If-None-Match") && req.get_header_value("If-None-Match") == summary->etag) {
        res.status = 304;
        return;
      }
      res.set_content(summary->json, kJson);
    } catch (const RequestError& e) {
      sendError(res, e.status(), e.what());
    }
  });
  server.Get("/api/teacher/grades.csv", [&](const httplib::Request& req, httplib::Response& res) {
    try {
      requireTeacher(classroom, req);
      res.set_header("Cache-Control", "no-store");
      res.set_header("Content-Disposition", "attachment; filename=\"grades.csv\"");
      res.set_content(classroom.summary()->csv, "text/csv; charset=utf-8");
    } catch (const RequestError& e) {
      sendError(res, e.status(), e.what());
    }
  });
}

}  // namespace rotlab::serve
