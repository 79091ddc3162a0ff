#pragma once
// A small real HTTP/1.1 server for tests of HTTP clients: it listens on 127.0.0.1 on an ephemeral port,
// serves each connection in its own thread (one request per connection, `Connection: close`), records
// every request and answers from a scripted queue, then a handler, then a default response. Each
// response can be delayed, truncated (more bytes announced than sent) or sent without a Content-Length.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

namespace plga::test {

/// What the server answers to one request.
struct HttpResponse {
  int status = 200;
  std::vector<std::pair<std::string, std::string>> headers;  ///< extra headers, e.g. {"Retry-After", "1"}
  std::string body;
  double delay_s = 0;              ///< seconds between reading the request and answering
  bool truncate = false;           ///< announce 1000 bytes more than the body, send the body, close
  bool no_content_length = false;  ///< no Content-Length: the body ends when the connection closes
};

/// One request as the server read it.
struct HttpRequest {
  std::string method;
  std::string path;
  std::string head;                                          ///< the request line and headers exactly as received
  std::vector<std::pair<std::string, std::string>> headers;  ///< names lower-cased, values trimmed
  std::string body;

  std::optional<std::string> header(std::string_view name) const {
    std::string lower(name);
    for (auto& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const auto& [k, v] : headers)
      if (k == lower) return v;
    return std::nullopt;
  }
};

class HttpServer {
 public:
  using Handler = std::function<HttpResponse(const HttpRequest&)>;

  HttpServer() {
    listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (listen_fd_ < 0) throw std::runtime_error("test server: socket() failed");
    const int one = 1;
    ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    addr.sin_port = 0;
    socklen_t len = sizeof addr;
    if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 || ::listen(listen_fd_, 64) != 0 ||
        ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
      ::close(listen_fd_);
      throw std::runtime_error("test server: cannot listen on 127.0.0.1");
    }
    port_ = ntohs(addr.sin_port);
    acceptor_ = std::thread([this] { accept_loop(); });
  }

  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  ~HttpServer() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    acceptor_.join();
    std::vector<std::thread> connections;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      connections.swap(connections_);
    }
    for (auto& t : connections) t.join();
    ::close(listen_fd_);
  }

  int port() const { return port_; }
  /// "http://127.0.0.1:PORT" followed by `path`.
  std::string url(const std::string& path = "/v1") const { return "http://127.0.0.1:" + std::to_string(port_) + path; }

  /// Answers the next request no earlier response was scripted for.
  void push(HttpResponse response) {
    std::lock_guard<std::mutex> lock(mutex_);
    script_.push_back(std::move(response));
  }
  /// Answers requests once the script is used up (when no handler is set).
  void set_default(HttpResponse response) {
    std::lock_guard<std::mutex> lock(mutex_);
    default_ = std::move(response);
  }
  /// Computes the answer from the request once the script is used up; runs on the connection's thread.
  void set_handler(Handler handler) {
    std::lock_guard<std::mutex> lock(mutex_);
    handler_ = std::move(handler);
  }

  /// Every request read so far, in the order they were completely read.
  std::vector<HttpRequest> requests() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return requests_;
  }
  std::size_t request_count() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return requests_.size();
  }
  /// The most requests that were being answered (read, response not yet sent) at the same time.
  int max_concurrent() const { return max_active_.load(); }

 private:
  bool stopping() {
    std::lock_guard<std::mutex> lock(mutex_);
    return stop_;
  }

  void accept_loop() {
    while (!stopping()) {
      pollfd p{listen_fd_, POLLIN, 0};
      if (::poll(&p, 1, 20) <= 0) continue;
      const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
      if (fd < 0) continue;
      std::lock_guard<std::mutex> lock(mutex_);
      connections_.emplace_back([this, fd] {
        serve(fd);
        ::close(fd);
      });
    }
  }

  // false when the peer closed, the server stops or nothing came for 10 s
  bool read_more(int fd, std::string& buffer) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!stopping() && std::chrono::steady_clock::now() < deadline) {
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, 20) <= 0) continue;
      char chunk[65536];
      const ssize_t n = ::recv(fd, chunk, sizeof chunk, 0);
      if (n <= 0) return false;
      buffer.append(chunk, static_cast<std::size_t>(n));
      return true;
    }
    return false;
  }

  static bool send_all(int fd, std::string_view data) {
    while (!data.empty()) {
      const ssize_t n = ::send(fd, data.data(), data.size(), MSG_NOSIGNAL);
      if (n <= 0) return false;
      data.remove_prefix(static_cast<std::size_t>(n));
    }
    return true;
  }

  static std::string trim(std::string_view s) {
    const auto a = s.find_first_not_of(" \t");
    if (a == std::string_view::npos) return "";
    const auto b = s.find_last_not_of(" \t");
    return std::string(s.substr(a, b - a + 1));
  }

  static std::string reason(int status) {
    switch (status) {
      case 200: return "OK";
      case 400: return "Bad Request";
      case 401: return "Unauthorized";
      case 403: return "Forbidden";
      case 404: return "Not Found";
      case 429: return "Too Many Requests";
      case 500: return "Internal Server Error";
      case 502: return "Bad Gateway";
      case 503: return "Service Unavailable";
      default: return "Status";
    }
  }

  void serve(int fd) {
    const timeval send_timeout{5, 0};
    ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &send_timeout, sizeof send_timeout);
    std::string buffer;
    std::size_t head_end;
    while ((head_end = buffer.find("\r\n\r\n")) == std::string::npos)
      if (buffer.size() > (1 << 20) || !read_more(fd, buffer)) return;

    HttpRequest request;
    request.head = buffer.substr(0, head_end + 2);
    std::size_t content_length = 0;
    bool expect_continue = false;
    std::size_t line_start = 0;
    for (bool first = true; line_start < head_end; first = false) {
      const auto line_end = buffer.find("\r\n", line_start);
      const std::string_view line(buffer.data() + line_start, line_end - line_start);
      line_start = line_end + 2;
      if (first) {
        const auto sp1 = line.find(' ');
        const auto sp2 = line.find(' ', sp1 + 1);
        request.method = std::string(line.substr(0, sp1));
        request.path = std::string(line.substr(sp1 + 1, sp2 - sp1 - 1));
        continue;
      }
      const auto colon = line.find(':');
      if (colon == std::string_view::npos) continue;
      std::string name(line.substr(0, colon));
      for (auto& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      std::string value = trim(line.substr(colon + 1));
      if (name == "content-length") content_length = std::stoul(value);
      if (name == "expect" && value == "100-continue") expect_continue = true;
      request.headers.emplace_back(std::move(name), std::move(value));
    }
    if (expect_continue && !send_all(fd, "HTTP/1.1 100 Continue\r\n\r\n")) return;
    request.body = buffer.substr(head_end + 4);
    while (request.body.size() < content_length)
      if (!read_more(fd, request.body)) return;

    // record and pick the answer together, so the n-th request read gets the n-th scripted response
    HttpResponse response;
    Handler handler;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      requests_.push_back(request);
      if (!script_.empty()) {
        response = std::move(script_.front());
        script_.pop_front();
      } else if (handler_) {
        handler = handler_;
      } else {
        response = default_;
      }
    }
    if (handler) response = handler(request);

    const int active = ++active_;
    for (int seen = max_active_.load(); active > seen && !max_active_.compare_exchange_weak(seen, active);) {
    }
    if (response.delay_s > 0) {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait_for(lock, std::chrono::duration<double>(response.delay_s), [this] { return stop_; });
    }
    // leave the count before the reply goes out: the client cannot send its next request any earlier
    --active_;
    if (stopping()) return;

    std::string out = "HTTP/1.1 " + std::to_string(response.status) + " " + reason(response.status) + "\r\n";
    for (const auto& [k, v] : response.headers) out += k + ": " + v + "\r\n";
    if (response.truncate)
      out += "Content-Length: " + std::to_string(response.body.size() + 1000) + "\r\n";
    else if (!response.no_content_length)
      out += "Content-Length: " + std::to_string(response.body.size()) + "\r\n";
    out += "Content-Type: application/json\r\nConnection: close\r\n\r\n";
    if (!send_all(fd, out)) return;
    send_all(fd, response.body);
    ::shutdown(fd, SHUT_WR);
  }

  int listen_fd_ = -1;
  int port_ = 0;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::deque<HttpResponse> script_;
  HttpResponse default_{500, {}, R"({"error":"test server: no scripted response"})"};
  Handler handler_;
  std::vector<HttpRequest> requests_;
  std::vector<std::thread> connections_;
  std::atomic<int> active_{0};
  std::atomic<int> max_active_{0};
  std::thread acceptor_;
};

}  // namespace plga::test
