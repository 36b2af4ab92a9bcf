// The arithmetic coder and the integer compressor, checked by encoding known random content and decoding it
// back, plus a hand-computed raw read and the behaviour on truncated or garbage streams.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "io_laz/arith_decoder.h"
#include "io_laz/arith_encoder.h"
#include "io_laz/int_codec.h"

namespace cc::laz {
namespace {

TEST(LazArithDecoder, RawShortReadIsTheTopBitsOfTheFirstBytes) {
  // length 0xFFFFFFFF >> 16 = 0xFFFF; 0x12345678 / 0xFFFF = 0x1234 (by hand).
  const uint8_t bytes[] = {0x12, 0x34, 0x56, 0x78, 0, 0, 0, 0};
  ArithDecoder dec;
  dec.start(bytes, bytes + sizeof bytes);
  EXPECT_EQ(dec.readShort(), 0x1234u);
}

enum class Op { Bit, Symbol, Raw, Int64 };
struct Step {
  Op op;
  int model;       // which model (bit or symbol) the step uses
  uint32_t bits;   // raw width
  uint64_t value;  // the known content
};

TEST(LazArithCoder, RoundTripsMixedModelsAndRawBits) {
  std::mt19937_64 rng(20260101);
  const uint32_t alphabets[] = {2, 3, 16, 17, 64, 128, 256, 516, 2048};
  std::vector<Step> steps;
  for (int i = 0; i < 200000; ++i) {
    const int kind = int(rng() % 10);
    Step s{};
    if (kind < 4) {
      s.op = Op::Bit;
      s.model = int(rng() % 3);
      // Skewed bits so the models adapt far from 1/2.
      s.value = (rng() % 100) < uint64_t(s.model == 0 ? 3 : s.model == 1 ? 50 : 97) ? 1 : 0;
    } else if (kind < 8) {
      s.op = Op::Symbol;
      s.model = int(rng() % 9);
      const uint32_t n = alphabets[s.model];
      // Mostly small symbols, sometimes anything, so both hot and rare paths are taken.
      s.value = (rng() % 4) ? rng() % std::min<uint32_t>(n, 4) : rng() % n;
    } else if (kind < 9) {
      s.op = Op::Raw;
      s.bits = uint32_t(1 + rng() % 32);
      s.value = rng() & ((s.bits == 32) ? 0xFFFFFFFFull : ((1ull << s.bits) - 1));
    } else {
      s.op = Op::Int64;
      s.value = rng();
    }
    steps.push_back(s);
  }

  std::vector<uint8_t> bytes;
  {
    ArithEncoder enc(bytes);
    BitModel bits[3];
    std::vector<SymbolModel> syms;
    for (uint32_t n : alphabets) syms.emplace_back(n, false);
    for (const Step& s : steps) {
      switch (s.op) {
        case Op::Bit: enc.encodeBit(bits[s.model], uint32_t(s.value)); break;
        case Op::Symbol: enc.encodeSymbol(syms[size_t(s.model)], uint32_t(s.value)); break;
        case Op::Raw: enc.writeBits(s.bits, uint32_t(s.value)); break;
        case Op::Int64: enc.writeInt64(s.value); break;
      }
    }
    enc.finish();
  }
  ArithDecoder dec;
  dec.start(bytes.data(), bytes.data() + bytes.size());
  BitModel bits[3];
  std::vector<SymbolModel> syms;
  for (uint32_t n : alphabets) syms.emplace_back(n, true);
  for (size_t i = 0; i < steps.size(); ++i) {
    const Step& s = steps[i];
    uint64_t got = 0;
    switch (s.op) {
      case Op::Bit: got = dec.decodeBit(bits[s.model]); break;
      case Op::Symbol: got = dec.decodeSymbol(syms[size_t(s.model)]); break;
      case Op::Raw: got = dec.readBits(s.bits); break;
      case Op::Int64: got = dec.readInt64(); break;
    }
    ASSERT_EQ(got, s.value) << "step " << i;
  }
}

TEST(LazArithCoder, DecoderNeverReadsPastAFinishedStream) {
  // The flush must cover the decoder's four bytes of look-ahead: a decoder limited to exactly the encoded
  // bytes decodes everything without touching its overrun allowance.
  for (int n : {0, 1, 2, 7, 1000}) {
    std::vector<uint8_t> bytes;
    ArithEncoder enc(bytes);
    SymbolModel m(256, false);
    for (int i = 0; i < n; ++i) enc.encodeSymbol(m, uint32_t(i * 37 % 256));
    enc.finish();
    ArithDecoder dec;
    dec.start(bytes.data(), bytes.data() + bytes.size());
    SymbolModel d(256, true);
    for (int i = 0; i < n; ++i) ASSERT_EQ(dec.decodeSymbol(d), uint32_t(i * 37 % 256));
    EXPECT_EQ(dec.overrun(), 0u) << n << " symbols";
  }
}

TEST(LazArithDecoder, TruncatedStreamThrowsInsteadOfDecodingForever) {
  const uint8_t bytes[] = {0x40, 0x00, 0x00, 0x01, 0x02};
  ArithDecoder dec;
  dec.start(bytes, bytes + sizeof bytes);
  EXPECT_THROW(
      {
        for (int i = 0; i < 1000; ++i) dec.readInt();
      },
      CorruptStream);
}

TEST(LazArithDecoder, GarbageNeverLeavesTheModelRange) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<uint8_t> bytes(64);
    for (auto& b : bytes) b = uint8_t(rng());
    ArithDecoder dec;
    SymbolModel m(516, true), small(6, true);
    try {
      dec.start(bytes.data(), bytes.data() + bytes.size());
      for (int i = 0; i < 10000; ++i) {
        ASSERT_LT(dec.decodeSymbol(m), 516u);
        ASSERT_LT(dec.decodeSymbol(small), 6u);
      }
    } catch (const CorruptStream&) {
      // running out of bytes is the expected end
    }
  }
}

TEST(LazIntCodec, RoundTripsDifferencesOfEveryMagnitude) {
  std::mt19937_64 rng(99);
  struct Case {
    uint32_t bits, contexts;
  };
  for (const Case c : {Case{32, 2}, Case{32, 22}, Case{16, 4}, Case{16, 1}, Case{8, 3}}) {
    std::vector<int32_t> preds, reals;
    std::vector<uint32_t> ctx;
    const int64_t lo = c.bits == 32 ? INT32_MIN : 0;
    const int64_t hi = c.bits == 32 ? INT32_MAX : (int64_t(1) << c.bits) - 1;
    for (int i = 0; i < 50000; ++i) {
      const int64_t pred = lo + int64_t(rng() % uint64_t(hi - lo + 1));
      int64_t real;
      const int mode = int(rng() % 4);
      if (mode == 0) real = pred;                                               // k = 0
      else if (mode == 1) real = pred + int64_t(rng() % 21) - 10;               // small k
      else if (mode == 2) real = lo + int64_t(rng() % uint64_t(hi - lo + 1));   // anything, wraps
      else real = (rng() & 1) ? lo : hi;                                        // the extremes
      if (real < lo || real > hi) real = pred;
      preds.push_back(int32_t(pred));
      reals.push_back(int32_t(real));
      ctx.push_back(uint32_t(rng() % c.contexts));
    }
    std::vector<uint8_t> bytes;
    {
      ArithEncoder enc(bytes);
      IntEncoder ie(c.bits, c.contexts);
      for (size_t i = 0; i < preds.size(); ++i) ie.encode(enc, preds[i], reals[i], ctx[i]);
      enc.finish();
    }
    ArithDecoder dec;
    dec.start(bytes.data(), bytes.data() + bytes.size());
    IntDecoder id(c.bits, c.contexts);
    for (size_t i = 0; i < preds.size(); ++i) {
      const int32_t got = id.decode(dec, preds[i], ctx[i]);
      // Values of narrower domains come back as their unsigned residue.
      const int32_t want = c.bits == 32 ? reals[i] : int32_t(uint32_t(reals[i]) & ((1u << c.bits) - 1));
      ASSERT_EQ(got, want) << "bits " << c.bits << " item " << i << " pred " << preds[i];
    }
  }
}

TEST(LazIntCodec, KReportsTheSignificantBitsOfTheDifference) {
  // k is the bit length of |d| (d > 0: of d - 1): differences 0, 1 give k 0; 2 gives 1; -5 gives 3 (by hand).
  std::vector<uint8_t> bytes;
  ArithEncoder enc(bytes);
  IntEncoder ie(32, 1);
  const int32_t diffs[] = {0, 1, 2, -5, 1000};
  const uint32_t wantK[] = {0, 0, 1, 3, 10};
  for (size_t i = 0; i < 5; ++i) {
    ie.encode(enc, 100, 100 + diffs[i]);
    EXPECT_EQ(ie.lastK(), wantK[i]) << diffs[i];
  }
  enc.finish();
  ArithDecoder dec;
  dec.start(bytes.data(), bytes.data() + bytes.size());
  IntDecoder id(32, 1);
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(id.decode(dec, 100), 100 + diffs[i]);
    EXPECT_EQ(id.lastK(), wantK[i]);
  }
}

}  // namespace
}  // namespace cc::laz
