#pragma once
// Stand-in for Vitis HLS's hls::stream when its headers are absent: the same member names and
// blocking semantics, so a Vitis install's own hls_stream.h can take this file's place.

#include <cstddef>
#include <deque>
#include <stdexcept>
#include <string>

namespace hls {

template <typename T>
class stream {
 public:
  stream() = default;
  explicit stream(const char* name) : name_(name) {}
  stream(const stream&) = delete;
  stream& operator=(const stream&) = delete;

  bool empty() const { return fifo_.empty(); }
  bool full() const { return false; }
  std::size_t size() const { return fifo_.size(); }

  // In C simulation a read of an empty stream is a deadlock; say so rather than hang.
  T read() {
    if (fifo_.empty()) throw std::logic_error("hls::stream '" + name_ + "': read while empty");
    T value = fifo_.front();
    fifo_.pop_front();
    return value;
  }
  void read(T& value) { value = read(); }
  bool read_nb(T& value) {
    if (fifo_.empty()) return false;
    value = read();
    return true;
  }
  void write(const T& value) { fifo_.push_back(value); }
  bool write_nb(const T& value) {
    write(value);
    return true;
  }
  void operator>>(T& value) { value = read(); }
  void operator<<(const T& value) { write(value); }

 private:
  std::string name_ = "stream";
  std::deque<T> fifo_;
};

}  // namespace hls
