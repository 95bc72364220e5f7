#pragma once
// Little-endian byte writing and bounds-checked reading for file formats.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace oe {

class ByteWriter {
 public:
  template <class T>
  void put(T v) {
    static_assert(std::is_trivially_copyable_v<T>);
    size_t n = bytes_.size();
    bytes_.resize(n + sizeof(T));
    std::memcpy(bytes_.data() + n, &v, sizeof(T));  // little-endian host (x86-64, arm64)
  }
  void putBytes(const void* p, size_t n) {
    const auto* b = static_cast<const uint8_t*>(p);
    bytes_.insert(bytes_.end(), b, b + n);
  }
  std::vector<uint8_t>& bytes() { return bytes_; }

 private:
  std::vector<uint8_t> bytes_;
};

// Every read checks the remaining size; after a failed read ok() is false and reads return zeros.
class ByteReader {
 public:
  ByteReader(const uint8_t* p, size_t n) : p_(p), n_(n) {}
  template <class T>
  T get() {
    T v{};
    if (!need(sizeof(T))) return v;
    std::memcpy(&v, p_ + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  const uint8_t* take(size_t n) {
    if (!need(n)) return nullptr;
    const uint8_t* r = p_ + pos_;
    pos_ += n;
    return r;
  }
  bool ok() const { return ok_; }
  size_t position() const { return pos_; }
  size_t remaining() const { return n_ - pos_; }

 private:
  bool need(size_t k) {
    if (!ok_ || k > n_ - pos_) return ok_ = false;
    return true;
  }
  const uint8_t* p_;
  size_t n_, pos_ = 0;
  bool ok_ = true;
};

}  // namespace oe
