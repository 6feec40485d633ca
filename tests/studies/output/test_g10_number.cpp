// append_g10 against the C library's printf("%.10g") (the reference it reproduces) on values
// chosen to break a hand-written formatter: exact ties at the 10th digit (printf rounds the exact
// binary value half to even), values a hair either side of the rounding and of the fixed /
// scientific switches (1e-4, 1e10), carries into a new digit (9.9999999996), every decade, every
// count of trailing zeros in every position, and random doubles of every sign and magnitude from
// 1e-30 to 1e30.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "studies/output/g10_number.hpp"

namespace spinfin::studies {
namespace {

std::string printf_g10(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

std::string g10(double x) {
  std::string s;
  append_g10(s, x);
  return s;
}

TEST(G10Number, SameBytesAsPrintf) {
  std::vector<double> xs = {0.0, -0.0, 1.0, -1.0, 0.1, 0.5, 1.5, 2.5, 12345678905.0, 12345678915.0,
                            99999999995.0, 9.9999999996, 9.9999999994, 9.99999999995, 0.00012345678905,
                            1234567890.0, 12345678901.0, 1e-4, 1e-5, 1e10, 1e9, 9999999999.0,
                            99999999990.0, 0.000099999999995, 1e-18, 1e27, 1e-19, 1e28, 1e300, 1e-300,
                            5e-324, std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
                            std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::quiet_NaN(), 2.0 / 3.0, 1.0 / 3.0, 6000.0, 35000.0,
                            // exact ties where the power of ten is exact: printf rounds the binary
                            // value half to even, the fast path must hand them over
                            1234567891.5, 1234567892.5, 123456789.25, 123456789.75, 12345.678905,
                            0.5, 2.5e9, 1e9 + 0.5};
  for (int k = -30; k <= 30; ++k) {
    const double p = std::pow(10.0, k);
    for (const double m : {1.0, 9.9999999995, 9.99999999949, 9.99999999951, 1.00000000005, 5.0, 1.23456789})
      for (const double v : {m * p, std::nextafter(m * p, 0.0), std::nextafter(m * p, 1e300)}) {
        xs.push_back(v);
        xs.push_back(-v);
      }
  }
  // Every count of trailing zero digits (1 to 9 of the ten) in every fixed-form position and
  // beyond: 1.2, 1.23, ... 1.23456789 and 1.234567891 times 10^k.
  for (int digits = 1; digits <= 10; ++digits) {
    const double m = std::floor(1234567891.0 / std::pow(10.0, 10 - digits)) / std::pow(10.0, digits - 1);
    for (int k = -7; k <= 12; ++k) {
      xs.push_back(m * std::pow(10.0, k));
      xs.push_back(-m * std::pow(10.0, k));
    }
  }
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> exponent(-30.0, 30.0), unit(0.0, 1.0);
  for (int i = 0; i < 300000; ++i) xs.push_back((unit(rng) < 0.5 ? -1.0 : 1.0) * std::pow(10.0, exponent(rng)));
  std::uniform_int_distribution<std::uint64_t> bits;
  for (int i = 0; i < 100000; ++i) {  // every bit pattern, subnormals and NaNs included
    const std::uint64_t b = bits(rng);
    double v;
    std::memcpy(&v, &b, sizeof v);
    xs.push_back(v);
  }
  int mismatches = 0;
  for (const double x : xs)
    if (g10(x) != printf_g10(x) && ++mismatches <= 10)
      ADD_FAILURE() << "%.10g of " << printf_g10(x) << " (%.17g " << std::hexfloat << x << ") printed as " << g10(x);
  EXPECT_EQ(mismatches, 0) << "of " << xs.size();
}

TEST(G10Number, Appends) {
  std::string s = "a,";
  append_g10(s, 0.25);
  append_g10(s, -1e-7);
  EXPECT_EQ(s, "a,0.25-1e-07");
}

}  // namespace
}  // namespace spinfin::studies
