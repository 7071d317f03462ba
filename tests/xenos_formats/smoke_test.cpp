#include <gtest/gtest.h>
#include "xenos_formats/float7e3.h"
TEST(Smoke, OneIs0x180) { EXPECT_EQ(xs::Float7e3::EncodeXeniaShiftThenRne(1.0f).Bits(), 0x180u); }
