// zlib_inflate (io/inflate.h) on streams that Python's zlib wrote, one per
// block type, and on broken ones.
#include "io/inflate.h"

#include <catch2/catch.hpp>
#include <string>

using tetfront::io::InflateError;
using tetfront::io::zlib_inflate;

namespace {

std::string from_hex(const std::string& hex) {
  std::string bytes;
  for (std::size_t i = 0; i + 1 < hex.size(); i += 2) bytes += char(std::stoi(hex.substr(i, 2), nullptr, 16));
  return bytes;
}

// zlib.compress(b"tetfront", 0): one stored block.
const std::string kStored = from_hex("7801010800f7ff74657466726f6e740f860377");
// zlib.compress(b"abcabcabcabc tetfront tetfront", 9): fixed Huffman codes.
const std::string kFixed = from_hex("78da4b4c4a4e84218592d492b4a2fcbc12380300b2240bc5");
// zlib.compress(("the quick brown fox jumps over the lazy dog; tetfront meshes
// the cube, the sphere and the torus. " * 3).encode(), 9): dynamic codes.
const std::string kDynamic = from_hex(
    "78dad58dc91180300cc45ad902181aa01a208670c5c176b8aa877117fca4d14316097b99fa059df09930f085b96c"
    "59c10709eccb6bfbdc083c3630b241381936d248eab52f1d554e9a2309a14dc1d5588ad68eff1ebc74af6967");

std::string dynamic_text() {
  std::string t;
  for (int i = 0; i < 3; ++i)
    t += "the quick brown fox jumps over the lazy dog; tetfront meshes the cube, the sphere and the torus. ";
  return t;
}

}  // namespace

TEST_CASE("inflate: stored, fixed and dynamic blocks", "[io][inflate]") {
  CHECK(zlib_inflate(kStored, 8) == "tetfront");
  CHECK(zlib_inflate(kFixed, 30) == "abcabcabcabc tetfront tetfront");
  const std::string text = dynamic_text();
  CHECK(zlib_inflate(kDynamic, text.size()) == text);
}

TEST_CASE("inflate: a broken stream names what is wrong", "[io][inflate]") {
  CHECK_THROWS_WITH(zlib_inflate("x", 1), "stream shorter than its 2-byte header");
  std::string bad = kStored;
  bad[0] = 0x79;  // compression method 9
  CHECK_THROWS_WITH(zlib_inflate(bad, 8), "not a deflate stream (bad zlib header)");
  bad = kStored;
  bad[1] = 0x02;
  CHECK_THROWS_WITH(zlib_inflate(bad, 8), "bad zlib header check bits");
  bad = kDynamic;
  bad.back() ^= 1;
  CHECK_THROWS_WITH(zlib_inflate(bad, dynamic_text().size()), "Adler-32 checksum mismatch");
  CHECK_THROWS_WITH(zlib_inflate(kDynamic.substr(0, kDynamic.size() - 2), dynamic_text().size()),
                    "stream ends before its Adler-32 checksum");
  CHECK_THROWS_WITH(zlib_inflate(kDynamic.substr(0, 40), dynamic_text().size()),
                    "stream ends inside a block");
  // The size the container promised, no more and no less.
  CHECK_THROWS_WITH(zlib_inflate(kFixed, 29), "more data than the header says");
  CHECK_THROWS_WITH(zlib_inflate(kFixed, 31), "less data than the header says");
  bad = kStored;
  bad[5] ^= 1;  // NLEN no longer LEN's complement
  CHECK_THROWS_WITH(zlib_inflate(bad, 8), "stored block length does not match its complement");
  // BFINAL 1, BTYPE 3.
  CHECK_THROWS_WITH(zlib_inflate(from_hex("780107"), 0), "invalid block type 3");
  // A fixed block whose first symbol copies 3 bytes from 1 back: nothing is there.
  CHECK_THROWS_WITH(zlib_inflate(from_hex("7801030200"), 3), "invalid distance too far back");
}
