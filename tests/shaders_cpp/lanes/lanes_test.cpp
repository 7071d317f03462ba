// The lane layer (shaders_cpp/lanes/) against the scalar code it must equal, bit for bit, on every Highway
// target compiled into this binary (each is forced in turn with hwy::SetSupportedTargetsForTest, and the
// test checks that the dispatched code really is that target's): the 14 transcendentals over every 4099th
// binary32 bit pattern (≈1.05 M inputs: all signs and binades, ±0, denormals, ±Inf, NaNs) plus random
// arguments in the shaders' ranges, and the exact float/mask/int operations over random and special values.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "shaders_cpp/lanes/lane_count.h"
#include "shaders_cpp/math/transcendentals.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "tests/shaders_cpp/lanes/lanes_test.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "shaders_cpp/lanes/float_lanes-inl.h"
#include "shaders_cpp/lanes/int_lanes-inl.h"
#include "shaders_cpp/lanes/mask_lanes-inl.h"
#include "shaders_cpp/lanes/transcendentals-inl.h"
#include "tests/test_hash.h"

HWY_BEFORE_NAMESPACE();
namespace xs::shaders::lanes::HWY_NAMESPACE {

int64_t CompiledTarget() { return HWY_TARGET; }

// Function `fn` (the order of kFunctionNames below) over n = a multiple of kLanes inputs.
void EvalFunction(int fn, const float* a, const float* b, float* out, size_t n) {
  for (size_t i = 0; i < n; i += kLanes) {
    const LaneF x = LoadF(a + i), y = LoadF(b + i);
    LaneF r;
    switch (fn) {
      case 0:
        r = Exp2(x);
        break;
      case 1:
        r = Exp(x);
        break;
      case 2:
        r = Log2(x);
        break;
      case 3:
        r = Log(x);
        break;
      case 4:
        r = Sin(x);
        break;
      case 5:
        r = Cos(x);
        break;
      case 6:
        r = Tan(x);
        break;
      case 7:
        r = Atan(x);
        break;
      case 8:
        r = Asin(x);
        break;
      case 9:
        r = Acos(x);
        break;
      case 10:
        r = Cbrt(x);
        break;
      case 11:
        r = Pow(x, y);
        break;
      case 12:
        r = Atan2(x, y);
        break;
      default:
        r = Hypot(x, y);
        break;
    }
    StoreF(r, out + i);
  }
}

// Operation `op` of the exact float/mask/int layer; mask results as 0/1 floats, int results as bit patterns.
void EvalOperation(int op, const float* a, const float* b, const float* c, float* out, size_t n) {
  for (size_t i = 0; i < n; i += kLanes) {
    const LaneF x = LoadF(a + i), y = LoadF(b + i), z = LoadF(c + i);
    LaneF r;
    switch (op) {
      case 0:
        r = x + y;
        break;
      case 1:
        r = x - y;
        break;
      case 2:
        r = x * y;
        break;
      case 3:
        r = x / y;
        break;
      case 4:
        r = Sqrt(x);
        break;
      case 5:
        r = Min(x, y);
        break;
      case 6:
        r = Max(x, y);
        break;
      case 7:
        r = Clamp(x, Min(y, z), Max(y, z));
        break;
      case 8:
        r = Floor(x);
        break;
      case 9:
        r = Select(x < y || z >= x, x * z, -y);
        break;
      case 10:
        r = Abs(x - z);
        break;
      case 11: {
        const uint32_t bits = ToBits(x <= y && !(z == x));
        for (size_t l = 0; l < kLanes; ++l) out[i + l] = static_cast<float>((bits >> l) & 1u);
        continue;
      }
      case 12:
        r = FromBits(ShiftRightLogical<3>(BitsOf(x)) ^ (ShiftLeft<5>(BitsOf(y)) + BitsOf(z)));
        break;
      default: {
        const LaneF finite = Select(IsNaN(x), SplatF(0.0f), x);
        r = ToFloat(TruncToInt(Clamp(finite, SplatF(-2.0e9f), SplatF(2.0e9f))) -
                    (BitsOf(y) & SplatI(0xFFFF)));
        break;
      }
    }
    StoreF(r, out + i);
  }
}

}  // namespace xs::shaders::lanes::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace xs::shaders::lanes {
HWY_EXPORT(CompiledTarget);
HWY_EXPORT(EvalFunction);
HWY_EXPORT(EvalOperation);

namespace {

constexpr const char* kFunctionNames[] = {"exp2", "exp",  "log2", "log",  "sin", "cos",   "tan",
                                          "atan", "asin", "acos", "cbrt", "pow", "atan2", "hypot"};

float Scalar(int fn, float x, float y) {
  switch (fn) {
    case 0:
      return shaders::Exp2(x);
    case 1:
      return shaders::Exp(x);
    case 2:
      return shaders::Log2(x);
    case 3:
      return shaders::Log(x);
    case 4:
      return shaders::Sin(x);
    case 5:
      return shaders::Cos(x);
    case 6:
      return shaders::Tan(x);
    case 7:
      return shaders::Atan(x);
    case 8:
      return shaders::Asin(x);
    case 9:
      return shaders::Acos(x);
    case 10:
      return shaders::Cbrt(x);
    case 11:
      return shaders::Pow(x, y);
    case 12:
      return shaders::Atan2(x, y);
    default:
      return shaders::Hypot(x, y);
  }
}

float ScalarOperation(int op, float x, float y, float z) {
  const auto bits = [](float f) { return std::bit_cast<int32_t>(f); };
  switch (op) {
    case 0:
      return x + y;
    case 1:
      return x - y;
    case 2:
      return x * y;
    case 3:
      return x / y;
    case 4:
      return std::sqrt(x);
    case 5:
      return std::min(x, y);
    case 6:
      return std::max(x, y);
    case 7: {
      const float lo = std::min(y, z), hi = std::max(y, z);
      return x < lo ? lo : (hi < x ? hi : x);  // std::clamp without its lo <= hi precondition on NaN
    }
    case 8:
      return std::floor(x);
    case 9:
      return (x < y || z >= x) ? x * z : -y;
    case 10:
      return std::fabs(x - z);
    case 11:
      return (x <= y && !(z == x)) ? 1.0f : 0.0f;
    case 12: {
      const uint32_t v = (static_cast<uint32_t>(bits(x)) >> 3) ^
                         ((static_cast<uint32_t>(bits(y)) << 5) + static_cast<uint32_t>(bits(z)));
      return std::bit_cast<float>(v);
    }
    default: {
      const float finite = x != x ? 0.0f : x;
      const float c = finite < -2.0e9f ? -2.0e9f : (2.0e9f < finite ? 2.0e9f : finite);
      return static_cast<float>(static_cast<int32_t>(c) - (bits(y) & 0xFFFF));
    }
  }
}

// Every 4099th bit pattern, the special values, then random arguments in [-range, range]; padded to lanes.
std::vector<float> Inputs(uint32_t seed, float range) {
  std::vector<float> v = {0.0f,
                          -0.0f,
                          1.0f,
                          -1.0f,
                          0.5f,
                          2.0f,
                          1e-45f,
                          -1e-45f,
                          1e-38f,
                          3.4e38f,
                          std::numeric_limits<float>::infinity(),
                          -std::numeric_limits<float>::infinity(),
                          std::numeric_limits<float>::quiet_NaN(),
                          -std::numeric_limits<float>::quiet_NaN(),
                          std::bit_cast<float>(0x7F800001u),
                          128.0f,
                          -150.0f,
                          88.7f,
                          1.5707964f,
                          3.1415927f};
  for (uint64_t bits = seed % 4099; bits < (uint64_t{1} << 32); bits += 4099) {
    v.push_back(std::bit_cast<float>(static_cast<uint32_t>(bits)));
  }
  for (uint32_t i = 0; i < 200000; ++i) {
    v.push_back(range * (static_cast<float>(test::TestHash(seed * 7919u + i) >> 8) * 0x1p-23f - 1.0f));
  }
  while (v.size() % kLanes != 0) v.push_back(0.25f);
  return v;
}

bool SameBits(float a, float b) { return std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b); }

template <class Body>
void ForEachTarget(const Body& body) {
  const std::vector<int64_t> targets = hwy::SupportedAndGeneratedTargets();
  ASSERT_FALSE(targets.empty());
  for (const int64_t target : targets) {
    hwy::SetSupportedTargetsForTest(target);
    ASSERT_EQ(HWY_DYNAMIC_DISPATCH(CompiledTarget)(), target) << hwy::TargetName(target);
    body(target);
  }
  hwy::SetSupportedTargetsForTest(0);
}

TEST(Lanes, TargetsCompiledAndRun) {
  std::string names;
  ForEachTarget([&](int64_t target) { names += std::string(" ") + hwy::TargetName(target); });
  std::printf("lane targets tested:%s\n", names.c_str());
  // The portable fallback is always among them, so a CPU without SSE4 still has a path.
  EXPECT_TRUE(names.find("EMU128") != std::string::npos || names.find("SCALAR") != std::string::npos)
      << names;
}

TEST(Lanes, TranscendentalsEqualTheScalarFunctionsOnEveryTarget) {
  for (int fn = 0; fn < 14; ++fn) {
    const std::vector<float> a = Inputs(static_cast<uint32_t>(fn) + 1u, fn == 4 || fn == 5 ? 40.0f : 4.0f);
    std::vector<float> b = Inputs(static_cast<uint32_t>(fn) + 101u, 4.0f);
    b.resize(a.size(), 2.5f);
    std::vector<float> out(a.size());
    ForEachTarget([&](int64_t target) {
      HWY_DYNAMIC_DISPATCH(EvalFunction)(fn, a.data(), b.data(), out.data(), a.size());
      size_t mismatches = 0;
      for (size_t i = 0; i < a.size(); ++i) {
        const float want = Scalar(fn, a[i], b[i]);
        if (!SameBits(out[i], want) && mismatches++ < 3) {
          ADD_FAILURE() << kFunctionNames[fn] << " on " << hwy::TargetName(target) << " at " << std::hexfloat
                        << a[i] << ", " << b[i] << ": lanes " << out[i] << ", scalar " << want << std::hex
                        << " (bits " << std::bit_cast<uint32_t>(a[i]) << ", " << std::bit_cast<uint32_t>(b[i])
                        << ": " << std::bit_cast<uint32_t>(out[i]) << " vs " << std::bit_cast<uint32_t>(want)
                        << ")";
        }
      }
      EXPECT_EQ(mismatches, 0u) << kFunctionNames[fn] << " on " << hwy::TargetName(target) << " over "
                                << a.size() << " inputs";
    });
  }
}

TEST(Lanes, ExactOperationsEqualScalarOnEveryTarget) {
  for (int op = 0; op < 14; ++op) {
    std::vector<float> a = Inputs(static_cast<uint32_t>(op) + 201u, 1e3f);
    std::vector<float> b = Inputs(static_cast<uint32_t>(op) + 301u, 1e3f);
    std::vector<float> c = Inputs(static_cast<uint32_t>(op) + 401u, 1e3f);
    b.resize(a.size(), 1.0f), c.resize(a.size(), -1.0f);
    std::vector<float> out(a.size());
    ForEachTarget([&](int64_t target) {
      HWY_DYNAMIC_DISPATCH(EvalOperation)(op, a.data(), b.data(), c.data(), out.data(), a.size());
      size_t mismatches = 0;
      for (size_t i = 0; i < a.size(); ++i) {
        const float want = ScalarOperation(op, a[i], b[i], c[i]);
        // The one documented freedom (float_lanes-inl.h): which NaN payload an arithmetic operation or
        // floor passes on (scalar floor is libm's, and the compiler may commute + and ×).
        const bool both_nan = std::isnan(out[i]) && std::isnan(want) && (op <= 3 || op == 8);
        if (!SameBits(out[i], want) && !both_nan && mismatches++ < 3) {
          ADD_FAILURE() << "operation " << op << " on " << hwy::TargetName(target) << " at " << std::hexfloat
                        << a[i] << ", " << b[i] << ", " << c[i] << ": lanes " << out[i] << ", scalar "
                        << want;
        }
      }
      EXPECT_EQ(mismatches, 0u) << "operation " << op << " on " << hwy::TargetName(target);
    });
  }
}

}  // namespace
}  // namespace xs::shaders::lanes
#endif  // HWY_ONCE
