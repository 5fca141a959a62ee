#include <gtest/gtest.h>

#include "hexloom/core/error.hpp"
#include "hexloom/journal/aprepro.hpp"

using namespace hexloom;
using namespace hexloom::journal;

TEST(Aprepro, ArithmeticAndPrecedence) {
  Aprepro a;
  EXPECT_EQ(std::get<double>(a.evaluate("1 + 2*3")), 7);
  EXPECT_EQ(std::get<double>(a.evaluate("2^3^2")), 512);
  EXPECT_EQ(std::get<double>(a.evaluate("-2^2")), -4);
  EXPECT_EQ(std::get<double>(a.evaluate("(1+2)*3")), 9);
  EXPECT_NEAR(std::get<double>(a.evaluate("sqrt(16) + sin(PI/2) + atan2(1,1)*4/PI")), 6.0, 1e-12);
  EXPECT_NEAR(std::get<double>(a.evaluate("pow(2, 10)")), 1024, 1e-12);
  EXPECT_EQ(std::get<double>(a.evaluate("1.5d2")), 150);
}

TEST(Aprepro, VariablesStringsComparisons) {
  Aprepro a;
  a.evaluate("x = 2");
  a.evaluate("name = 'core'");
  EXPECT_EQ(std::get<double>(a.evaluate("x*5")), 10);
  EXPECT_EQ(std::get<std::string>(a.evaluate("name")), "core");
  EXPECT_EQ(std::get<double>(a.evaluate("x > 1 && x < 3")), 1);
  EXPECT_EQ(std::get<double>(a.evaluate("name == 'core'")), 1);
  EXPECT_EQ(std::get<double>(a.evaluate("x == 2 ? 10 : 20")), 10);
}

TEST(Aprepro, SubstituteInlineAndDefinitions) {
  Aprepro a;
  EXPECT_EQ(a.substitute("#{w = 4}"), "#4");
  EXPECT_EQ(a.substitute("brick x {w*2.5} y {w}"), "brick x 10 y 4");
  EXPECT_EQ(a.substitute("volume 1 name '{s = \"abc\"}'"), "volume 1 name 'abc'");
  EXPECT_EQ(a.substitute("x ${w+1}"), "x 5");
}

TEST(Aprepro, UndefinedVariableIsAnError) {
  Aprepro a;
  try {
    a.evaluate("y + 1");
    FAIL();
  } catch (const JournalError& e) {
    EXPECT_NE(std::string(e.what()).find("undefined variable 'y'"), std::string::npos);
  }
  EXPECT_THROW(a.substitute("brick x {1/0}"), JournalError);
  EXPECT_THROW(a.substitute("brick x {1+"), JournalError);
  EXPECT_THROW(a.evaluate("nosuchfn(1)"), JournalError);
}
