// Buffered text output that appears at its path whole or not at all.
#pragma once
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>

namespace tetfront::io {

// Buffered output to "<path>.tmp<pid>", renamed onto `path` by commit(). The
// destructor removes the temporary file unless commit() succeeded, so an
// exception anywhere while writing leaves no file behind.
class AtomicWriter {
 public:
  explicit AtomicWriter(std::string path)
      : path_(std::move(path)), temp_path_(path_ + ".tmp" + std::to_string(getpid())) {
    file_ = std::fopen(temp_path_.c_str(), "wb");
    if (!file_) fail("cannot create " + temp_path_);
    buffer_.reserve(kFlushSize + 256);
  }
  AtomicWriter(const AtomicWriter&) = delete;
  AtomicWriter& operator=(const AtomicWriter&) = delete;
  ~AtomicWriter() {
    if (committed_) return;
    if (file_) std::fclose(file_);
    std::remove(temp_path_.c_str());
  }

  AtomicWriter& text(std::string_view s) {
    buffer_.append(s.data(), s.size());
    drain_if_full();
    return *this;
  }
  AtomicWriter& ch(char c) {
    buffer_ += c;
    return *this;
  }
  // Exactly what printf("%.17g") prints, which reads back bit-exact.
  AtomicWriter& real(double x) {
    char digits[40];
    const auto end = std::to_chars(digits, digits + sizeof digits, x,
                                   std::chars_format::general, 17).ptr;
    return text(std::string_view(digits, end - digits));
  }
  // The shortest text that reads back bit-exact (for derived quantities).
  AtomicWriter& shortest(double x) {
    char digits[40];
    const auto end = std::to_chars(digits, digits + sizeof digits, x).ptr;
    return text(std::string_view(digits, end - digits));
  }
  AtomicWriter& integer(long long i) {
    char digits[24];
    const auto end = std::to_chars(digits, digits + sizeof digits, i).ptr;
    return text(std::string_view(digits, end - digits));
  }

  void commit() {
    finish();
    publish();
  }
  // commit() in two steps, for a set of files that appear together: finish
  // them all (the temporary files complete), then publish them all.
  void finish() {
    drain();
    FILE* file = file_;
    file_ = nullptr;
    if (std::fclose(file) != 0) fail("cannot write " + temp_path_);
  }
  void publish() {
    if (std::rename(temp_path_.c_str(), path_.c_str()) != 0)
      fail("cannot rename " + temp_path_ + " to " + path_);
    committed_ = true;
  }
  const std::string& path() const { return path_; }

 private:
  static constexpr std::size_t kFlushSize = std::size_t(1) << 20;

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(path_ + ": " + what + ": " + std::strerror(errno));
  }
  void drain_if_full() {
    if (buffer_.size() >= kFlushSize) drain();
  }
  void drain() {
    if (!buffer_.empty() && std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size())
      fail("cannot write " + temp_path_);
    buffer_.clear();
  }

  std::string path_, temp_path_;
  FILE* file_ = nullptr;
  std::string buffer_;
  bool committed_ = false;
};

}  // namespace tetfront::io
