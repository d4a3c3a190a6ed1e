#include "io/inflate.h"

#include <array>
#include <cstdint>
#include <utility>

namespace tetfront::io {
namespace {

constexpr int kMaxBits = 15;  // the longest deflate code

// Reads bits least significant first, as deflate packs them.
class BitReader {
 public:
  explicit BitReader(std::string_view in) : in_(in) {}
  int bit() {
    if (bits_ == 0) {
      if (pos_ >= in_.size()) throw InflateError("stream ends inside a block");
      buffer_ = static_cast<unsigned char>(in_[pos_++]);
      bits_ = 8;
    }
    const int b = buffer_ & 1;
    buffer_ >>= 1;
    --bits_;
    return b;
  }
  unsigned bits(int n) {
    unsigned value = 0;
    for (int i = 0; i < n; ++i) value |= unsigned(bit()) << i;
    return value;
  }
  void to_byte_boundary() { bits_ = 0; }
  std::size_t byte_pos() const { return pos_; }
  std::string_view rest() const { return in_.substr(pos_); }
  void skip_bytes(std::size_t n) { pos_ += n; }

 private:
  std::string_view in_;
  std::size_t pos_ = 0;
  unsigned buffer_ = 0;
  int bits_ = 0;
};

// A canonical Huffman code: how many codes of each length, and the symbols
// in code order (by length, then symbol).
class Huffman {
 public:
  // From the code length of each symbol (0: unused). An over-subscribed set
  // of lengths is no prefix code; an incomplete one decodes until a missing
  // code is met.
  Huffman(const int* lengths, int symbols) {
    for (int s = 0; s < symbols; ++s) ++count_[lengths[s]];
    int left = 1;
    for (int len = 1; len <= kMaxBits; ++len) {
      left = 2 * left - count_[len];
      if (left < 0) throw InflateError("invalid code lengths (over-subscribed)");
    }
    std::array<int, kMaxBits + 2> offset{};
    for (int len = 1; len <= kMaxBits; ++len) offset[len + 1] = offset[len] + count_[len];
    for (int s = 0; s < symbols; ++s)
      if (lengths[s] != 0) sorted_[offset[lengths[s]]++] = s;
  }
  // Reads one code: walks the lengths, comparing the code read so far with
  // the first code of each length.
  int decode(BitReader& in) const {
    int code = 0, first = 0, index = 0;
    for (int len = 1; len <= kMaxBits; ++len) {
      code |= in.bit();
      const int count = count_[len];
      if (code - first < count) return sorted_[index + code - first];
      index += count;
      first = (first + count) << 1;
      code <<= 1;
    }
    throw InflateError("invalid Huffman code");
  }

 private:
  std::array<int, kMaxBits + 1> count_{};
  std::array<int, 320> sorted_{};
};

constexpr int kLengthBase[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                 31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr int kLengthExtra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                  2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
constexpr int kDistanceBase[30] = {1,    2,    3,    4,    5,    7,     9,     13,    17,  25,
                                   33,   49,   65,   97,   129,  193,   257,   385,   513, 769,
                                   1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
constexpr int kDistanceExtra[30] = {0, 0, 0, 0, 1, 1, 2, 2,  3,  3,  4,  4,  5,  5,  6,
                                    6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};

class Inflater {
 public:
  Inflater(std::string_view in, std::size_t expected) : in_(in), expected_(expected) {
    out_.reserve(expected);
  }

  std::string run() {
    for (bool last = false; !last;) {
      last = in_.bit() == 1;
      switch (in_.bits(2)) {
        case 0: stored_block(); break;
        case 1: fixed_block(); break;
        case 2: dynamic_block(); break;
        default: throw InflateError("invalid block type 3");
      }
    }
    in_.to_byte_boundary();
    return std::move(out_);
  }
  std::string_view rest() const { return in_.rest(); }

 private:
  void put(char c) {
    if (out_.size() == expected_) throw InflateError("more data than the header says");
    out_.push_back(c);
  }

  void stored_block() {
    in_.to_byte_boundary();
    const std::string_view head = in_.rest();
    if (head.size() < 4) throw InflateError("stream ends inside a stored block's length");
    const unsigned len = unsigned(static_cast<unsigned char>(head[0])) |
                         unsigned(static_cast<unsigned char>(head[1])) << 8;
    const unsigned nlen = unsigned(static_cast<unsigned char>(head[2])) |
                          unsigned(static_cast<unsigned char>(head[3])) << 8;
    if ((len ^ 0xffffu) != nlen) throw InflateError("stored block length does not match its complement");
    if (head.size() - 4 < len) throw InflateError("stream ends inside a stored block");
    for (unsigned i = 0; i < len; ++i) put(head[4 + i]);
    in_.skip_bytes(4 + len);
  }

  void fixed_block() {
    static const auto codes = [] {
      int lengths[288 + 30];
      for (int s = 0; s < 288; ++s) lengths[s] = s < 144 ? 8 : s < 256 ? 9 : s < 280 ? 7 : 8;
      for (int s = 0; s < 30; ++s) lengths[288 + s] = 5;
      return std::pair<Huffman, Huffman>(Huffman(lengths, 288), Huffman(lengths + 288, 30));
    }();
    symbols(codes.first, codes.second);
  }

  void dynamic_block() {
    const int literals = int(in_.bits(5)) + 257, distances = int(in_.bits(5)) + 1;
    const int length_codes = int(in_.bits(4)) + 4;
    if (literals > 286 || distances > 30) throw InflateError("too many length or distance codes");
    static constexpr int kOrder[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};
    int lengths[320] = {};
    for (int i = 0; i < length_codes; ++i) lengths[kOrder[i]] = int(in_.bits(3));
    const Huffman length_code(lengths, 19);
    for (int i = 0; i < literals + distances;) {
      const int symbol = length_code.decode(in_);
      if (symbol < 16) {
        lengths[i++] = symbol;
        continue;
      }
      int repeat, value = 0;
      if (symbol == 16) {
        if (i == 0) throw InflateError("a repeated code length with none before it");
        value = lengths[i - 1];
        repeat = 3 + int(in_.bits(2));
      } else {
        repeat = symbol == 17 ? 3 + int(in_.bits(3)) : 11 + int(in_.bits(7));
      }
      if (i + repeat > literals + distances) throw InflateError("too many code lengths");
      while (repeat-- > 0) lengths[i++] = value;
    }
    if (lengths[256] == 0) throw InflateError("no end-of-block code");
    symbols(Huffman(lengths, literals), Huffman(lengths + literals, distances));
  }

  // Literals and length-distance copies up to the end-of-block code.
  void symbols(const Huffman& literal, const Huffman& distance) {
    for (;;) {
      const int symbol = literal.decode(in_);
      if (symbol < 256) {
        put(char(symbol));
        continue;
      }
      if (symbol == 256) return;
      const int l = symbol - 257;
      if (l >= 29) throw InflateError("invalid length code");
      const int length = kLengthBase[l] + int(in_.bits(kLengthExtra[l]));
      const int d = distance.decode(in_);
      if (d >= 30) throw InflateError("invalid distance code");
      const std::size_t back = std::size_t(kDistanceBase[d]) + in_.bits(kDistanceExtra[d]);
      if (back > out_.size()) throw InflateError("invalid distance too far back");
      for (int k = 0; k < length; ++k) put(out_[out_.size() - back]);
    }
  }

  BitReader in_;
  std::size_t expected_;
  std::string out_;
};

std::uint32_t adler32(std::string_view data) {
  std::uint32_t a = 1, b = 0;
  for (const char c : data) {
    a = (a + static_cast<unsigned char>(c)) % 65521;
    b = (b + a) % 65521;
  }
  return b << 16 | a;
}

}  // namespace

std::string zlib_inflate(std::string_view in, std::size_t expected_size) {
  if (in.size() < 2) throw InflateError("stream shorter than its 2-byte header");
  const unsigned cmf = static_cast<unsigned char>(in[0]), flg = static_cast<unsigned char>(in[1]);
  if ((cmf & 0x0f) != 8 || (cmf >> 4) > 7) throw InflateError("not a deflate stream (bad zlib header)");
  if ((cmf * 256 + flg) % 31 != 0) throw InflateError("bad zlib header check bits");
  if (flg & 0x20) throw InflateError("a preset dictionary is not supported");
  Inflater inflater(in.substr(2), expected_size);
  std::string out = inflater.run();
  if (out.size() != expected_size) throw InflateError("less data than the header says");
  const std::string_view tail = inflater.rest();
  if (tail.size() < 4) throw InflateError("stream ends before its Adler-32 checksum");
  std::uint32_t stored = 0;
  for (int k = 0; k < 4; ++k) stored = stored << 8 | static_cast<unsigned char>(tail[k]);
  if (stored != adler32(out)) throw InflateError("Adler-32 checksum mismatch");
  return out;
}

}  // namespace tetfront::io
