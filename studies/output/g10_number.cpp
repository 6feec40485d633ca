#include "studies/output/g10_number.hpp"

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace spinfin::studies {

static_assert(std::endian::native == std::endian::little, "write_g10 reads eight digit characters as one little-endian word");

namespace {

char* write_g10_slow(char* p, double x) {
  return std::to_chars(p, p + kG10MaxChars, x, std::chars_format::general, 10).ptr;
}

// 10^k = mantissa 2^exponent for k = -27 ... 27, the mantissa in [2^63, 2^64) rounded to nearest,
// computed with exact rational arithmetic: exact for k = 0 ... 27 (5^27 < 2^64), rounded (relative
// error <= 2^-64) where marked.
struct Pow10 {
  std::uint64_t mantissa;
  int exponent;
};
constexpr int kMinPow10 = -27, kMaxPow10 = 27;
constexpr Pow10 kPow10[] = {
    {0x9e74d1b791e07e48ULL, -153},  // 1e-27 (rounded)
    {0xc612062576589ddbULL, -150},  // 1e-26 (rounded)
    {0xf79687aed3eec551ULL, -147},  // 1e-25 (rounded)
    {0x9abe14cd44753b53ULL, -143},  // 1e-24 (rounded)
    {0xc16d9a0095928a27ULL, -140},  // 1e-23 (rounded)
    {0xf1c90080baf72cb1ULL, -137},  // 1e-22 (rounded)
    {0x971da05074da7befULL, -133},  // 1e-21 (rounded)
    {0xbce5086492111aebULL, -130},  // 1e-20 (rounded)
    {0xec1e4a7db69561a5ULL, -127},  // 1e-19 (rounded)
    {0x9392ee8e921d5d07ULL, -123},  // 1e-18 (rounded)
    {0xb877aa3236a4b449ULL, -120},  // 1e-17 (rounded)
    {0xe69594bec44de15bULL, -117},  // 1e-16 (rounded)
    {0x901d7cf73ab0acd9ULL, -113},  // 1e-15 (rounded)
    {0xb424dc35095cd80fULL, -110},  // 1e-14 (rounded)
    {0xe12e13424bb40e13ULL, -107},  // 1e-13 (rounded)
    {0x8cbccc096f5088ccULL, -103},  // 1e-12 (rounded)
    {0xafebff0bcb24aaffULL, -100},  // 1e-11 (rounded)
    {0xdbe6fecebdedd5bfULL, -97},  // 1e-10 (rounded)
    {0x89705f4136b4a597ULL, -93},  // 1e-9 (rounded)
    {0xabcc77118461cefdULL, -90},  // 1e-8 (rounded)
    {0xd6bf94d5e57a42bcULL, -87},  // 1e-7 (rounded)
    {0x8637bd05af6c69b6ULL, -83},  // 1e-6 (rounded)
    {0xa7c5ac471b478423ULL, -80},  // 1e-5 (rounded)
    {0xd1b71758e219652cULL, -77},  // 1e-4 (rounded)
    {0x83126e978d4fdf3bULL, -73},  // 1e-3 (rounded)
    {0xa3d70a3d70a3d70aULL, -70},  // 1e-2 (rounded)
    {0xcccccccccccccccdULL, -67},  // 1e-1 (rounded)
    {0x8000000000000000ULL, -63},  // 1e0
    {0xa000000000000000ULL, -60},  // 1e1
    {0xc800000000000000ULL, -57},  // 1e2
    {0xfa00000000000000ULL, -54},  // 1e3
    {0x9c40000000000000ULL, -50},  // 1e4
    {0xc350000000000000ULL, -47},  // 1e5
    {0xf424000000000000ULL, -44},  // 1e6
    {0x9896800000000000ULL, -40},  // 1e7
    {0xbebc200000000000ULL, -37},  // 1e8
    {0xee6b280000000000ULL, -34},  // 1e9
    {0x9502f90000000000ULL, -30},  // 1e10
    {0xba43b74000000000ULL, -27},  // 1e11
    {0xe8d4a51000000000ULL, -24},  // 1e12
    {0x9184e72a00000000ULL, -20},  // 1e13
    {0xb5e620f480000000ULL, -17},  // 1e14
    {0xe35fa931a0000000ULL, -14},  // 1e15
    {0x8e1bc9bf04000000ULL, -10},  // 1e16
    {0xb1a2bc2ec5000000ULL, -7},  // 1e17
    {0xde0b6b3a76400000ULL, -4},  // 1e18
    {0x8ac7230489e80000ULL, 0},  // 1e19
    {0xad78ebc5ac620000ULL, 3},  // 1e20
    {0xd8d726b7177a8000ULL, 6},  // 1e21
    {0x878678326eac9000ULL, 10},  // 1e22
    {0xa968163f0a57b400ULL, 13},  // 1e23
    {0xd3c21bcecceda100ULL, 16},  // 1e24
    {0x84595161401484a0ULL, 20},  // 1e25
    {0xa56fa5b99019a5c8ULL, 23},  // 1e26
    {0xcecb8f27f4200f3aULL, 26},  // 1e27
};
static_assert(sizeof kPow10 / sizeof kPow10[0] == kMaxPow10 - kMinPow10 + 1);

__extension__ typedef unsigned __int128 Uint128;

// "00" "01" ... "99": the two digits of 0..99.
constexpr std::array<char, 200> kDigitPairs = [] {
  std::array<char, 200> t{};
  for (int i = 0; i < 100; ++i) {
    t[static_cast<std::size_t>(2 * i)] = static_cast<char>('0' + i / 10);
    t[static_cast<std::size_t>(2 * i + 1)] = static_cast<char>('0' + i % 10);
  }
  return t;
}();

// s = a 10^k as a fixed-point number of `shift` fraction bits: a = m 2^q exactly, so
// m x mantissa is exact in 128 bits and s carries only the table's rounding (<= 2^-64 relative,
// < 6e-10 absolute for s < 1e10).
struct Scaled {
  std::uint64_t whole = 0;
  Uint128 fraction = 0;
  int shift = 0;
  bool usable = false;  // shift in range (always for the s of a formatted number)
};
Scaled scaled(std::uint64_t m, int q, int k) {
  const Pow10& p = kPow10[k - kMinPow10];
  const Uint128 product = static_cast<Uint128>(m) * p.mantissa;
  Scaled s;
  s.shift = -(q + p.exponent);
  if (s.shift < 64 || s.shift > 120) return s;  // never for the s of a formatted number (shift 78-91)
  s.whole = static_cast<std::uint64_t>(product >> s.shift);
  s.fraction = product & ((static_cast<Uint128>(1) << s.shift) - 1);
  s.usable = true;
  return s;
}

}  // namespace

char* write_g10(char* p, double x) {
  const double a = std::fabs(x);
  if (!(a >= 1e-18 && a < 1e27)) {  // also zero, NaN, infinities
    return write_g10_slow(p, x);
  }
  // a = m 2^q exactly (a >= 1e-18 is normal).
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(a);
  const int binary_exponent = static_cast<int>((bits >> 52) & 0x7ff) - 1023;
  const std::uint64_t m = (bits & ((std::uint64_t{1} << 52) - 1)) | (std::uint64_t{1} << 52);
  const int q = binary_exponent - 52;
  // Decimal exponent X of a (floor(binary_exponent log10 2) in integers, equal to the double
  // product's floor over the whole exponent range, then corrected) so that a * 10^(9 - X) is in
  // [1e9, 1e10): the ten significant digits before the point. Every scale is checked against
  // the table before it is used (the estimate can be one below near a ~ 1e-18).
  const auto beyond_table = [](int x_exponent) { return 9 - x_exponent > kMaxPow10 || 9 - x_exponent < kMinPow10; };
  int e = (binary_exponent * 78913) >> 18;
  if (beyond_table(e)) return write_g10_slow(p, x);
  Scaled s = scaled(m, q, 9 - e);
  for (int i = 0; i < 2 && s.usable && (s.whole < 1'000'000'000ULL || s.whole >= 10'000'000'000ULL); ++i) {
    e += s.whole < 1'000'000'000ULL ? -1 : 1;
    if (beyond_table(e)) return write_g10_slow(p, x);
    s = scaled(m, q, 9 - e);
  }
  if (!s.usable) return write_g10_slow(p, x);
  // s is within 6e-10 of the exact a 10^(9-X): the rounding is decided unless the exact value
  // is within 2^-19 (1.9e-6) of a tie (then printf's rounding of the exact binary value decides).
  const Uint128 half = static_cast<Uint128>(1) << (s.shift - 1);
  const Uint128 window = static_cast<Uint128>(1) << (s.shift - 19);
  if ((s.fraction > half ? s.fraction - half : half - s.fraction) < window) return write_g10_slow(p, x);
  std::uint64_t n = s.whole + (s.fraction > half ? 1 : 0);
  if (n >= 10'000'000'000ULL) {  // 9.9999999996 -> 10.00000000: one more digit before the point
    n /= 10;
    ++e;
  }
  // The ten digits, in two independent halves of five (shorter dependency chains than five
  // divisions by 100 in a row), then scratch: the copies below move 16 bytes at a time.
  char d[32] = {};
  const auto five = [](std::uint32_t v, char* out) {  // v < 100000
    const std::uint32_t rest = v % 10000, high = rest / 100, low = rest % 100;
    out[0] = static_cast<char>('0' + v / 10000);
    std::memcpy(out + 1, &kDigitPairs[2 * high], 2);
    std::memcpy(out + 3, &kDigitPairs[2 * low], 2);
  };
  five(static_cast<std::uint32_t>(n / 100000), d);
  five(static_cast<std::uint32_t>(n % 100000), d + 5);
  // Trailing '0' digits (at most 9: n >= 1e9) from the last eight characters as one word:
  // its high zero bytes after subtracting '0' from each (little-endian: d[9] is the top byte).
  std::uint64_t tail = 0;
  std::memcpy(&tail, d + 2, 8);
  tail ^= 0x3030303030303030ULL;
  const int zeros = tail == 0 ? (d[1] == '0' ? 9 : 8) : std::countl_zero(tail) / 8;
  const int significant = 10 - zeros;

  if (x < 0) *p++ = '-';
  if (e >= 0 && e < 10) {  // %g's fixed form, trailing zeros dropped: ddd.ddd
    std::memcpy(p, d, 16);
    if (significant > e + 1) {
      p[e + 1] = '.';
      std::memcpy(p + e + 2, d + e + 1, 16);
      p += significant + 1;
    } else {
      p += e + 1;
    }
  } else if (e < 0 && e >= -4) {  // 0.000ddd
    std::memcpy(p, "0.000000", 8);
    std::memcpy(p + 1 - e, d, 16);
    p += 1 - e + significant;
  } else {  // d.ddde+XX
    *p++ = d[0];
    if (significant > 1) {
      *p++ = '.';
      for (int i = 1; i < significant; ++i) *p++ = d[i];
    }
    *p++ = 'e';
    *p++ = e < 0 ? '-' : '+';
    const int magnitude = e < 0 ? -e : e;
    if (magnitude < 10) *p++ = '0';
    p = std::to_chars(p, p + 4, magnitude).ptr;  // |exponent| <= 27 here
  }
  return p;
}

void append_g10(std::string& out, double x) {
  char buf[kG10MaxChars];
  out.append(buf, write_g10(buf, x));
}

}  // namespace spinfin::studies
