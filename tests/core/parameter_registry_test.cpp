// The parameter registry: its entries are consistent with PointSpec, validate() checks each
// range by the parameter's name, and every enum is spelled once.

#include "bikeofc/core/parameter_registry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "bikeofc/core/check.hpp"
#include "enum_names.hpp"

namespace bikeofc::core {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(ParameterRegistry, NamesAreUniqueAndFindable) {
  std::set<std::string_view> names;
  for (const Parameter& parameter : parameters()) {
    EXPECT_TRUE(names.insert(parameter.name).second) << parameter.name;
    EXPECT_EQ(find_parameter(parameter.name), &parameter);
    EXPECT_FALSE(parameter.help.empty()) << parameter.name;
  }
  EXPECT_EQ(find_parameter("no_such_parameter"), nullptr);
}

TEST(ParameterRegistry, EachEntryHasTheAccessorsOfItsType) {
  for (const Parameter& parameter : parameters()) {
    if (parameter.is_numeric()) {
      EXPECT_TRUE(parameter.set_number && parameter.get_number) << parameter.name;
      EXPECT_FALSE(parameter.set_choice || parameter.get_choice) << parameter.name;
      EXPECT_TRUE(parameter.choices.empty()) << parameter.name;
    } else {
      EXPECT_TRUE(parameter.set_choice && parameter.get_choice) << parameter.name;
      EXPECT_FALSE(parameter.set_number || parameter.get_number) << parameter.name;
      EXPECT_GE(parameter.choices.size(), 2u) << parameter.name;
    }
  }
}

TEST(ParameterRegistry, DefaultsArePointSpecsAndInsideTheirRanges) {
  for (const Parameter& parameter : parameters()) {
    const PointSpec defaults = parameter.default_point();
    EXPECT_TRUE(validate(defaults).empty()) << parameter.name;
    if (!parameter.is_numeric()) continue;
    EXPECT_TRUE(parameter.range.contains(parameter.get_number(defaults))) << parameter.name;
  }
}

// A law's parameters exist only on points of its controller: the accessors of the other
// law's are a broken invariant, not a silent default.
TEST(ParameterRegistry, ALawsParametersBelongToItsControllerOnly) {
  const Parameter* fraction = find_parameter("motor_fraction");
  const Parameter* gain = find_parameter("kb2");
  ASSERT_TRUE(fraction && gain);
  EXPECT_EQ(fraction->controller_only, ControllerKind::ofc);
  EXPECT_EQ(gain->controller_only, ControllerKind::pd_delay);
  EXPECT_FALSE(find_parameter("speed_fraction")->controller_only.has_value());
  PointSpec rider;
  find_parameter("controller")->set_choice(rider, "pd_delay");
  EXPECT_FALSE(fraction->applies_to(rider));
  EXPECT_TRUE(gain->applies_to(rider));
  EXPECT_THROW(fraction->get_number(rider), InternalError);
  EXPECT_EQ(fraction->not_applicable_message(rider),
            "motor_fraction: applies to controller \"ofc\" only, and this point's controller is "
            "\"pd_delay\"");
  // Switching the controller gives the other law its defaults.
  gain->set_number(rider, 7.0);
  find_parameter("controller")->set_choice(rider, "ofc");
  EXPECT_EQ(fraction->get_number(rider), 1.0);
  find_parameter("controller")->set_choice(rider, "pd_delay");
  EXPECT_EQ(gain->get_number(rider), wang_yi_liu_subject(RiderSubject::A).gains.kb2);
}

TEST(ParameterRegistry, EveryChoiceSetsWhatItsGetterReadsBack) {
  for (const Parameter& parameter : parameters()) {
    if (parameter.is_numeric()) continue;
    for (std::string_view choice : parameter.choices) {
      PointSpec point = parameter.default_point();
      if (choice == "custom") continue;  // subject: keeps the values, whatever they are
      parameter.set_choice(point, choice);
      EXPECT_EQ(parameter.get_choice(point), choice) << parameter.name;
    }
  }
}

TEST(ParameterRegistry, EveryNumberSetsWhatItsGetterReadsBack) {
  for (const Parameter& parameter : parameters()) {
    if (!parameter.is_numeric()) continue;
    PointSpec point = parameter.default_point();
    const double value = parameter.range.low_open || parameter.type == ParameterType::integer
                             ? std::floor(parameter.range.high)
                             : parameter.range.low;
    parameter.set_number(point, value);
    EXPECT_EQ(parameter.get_number(point), value) << parameter.name;
  }
}

// Just outside each end of each range, validate() names the parameter; just inside, it does not.
TEST(ParameterRegistry, ValidateReportsAValueOutsideItsRangeByTheParametersName) {
  for (const Parameter& parameter : parameters()) {
    if (!parameter.is_numeric() || parameter.shorthand) continue;
    const auto errors_at = [&](double value) {
      PointSpec point = parameter.default_point();
      parameter.set_number(point, value);
      std::set<std::string> fields;
      for (const FieldError& error : validate(point)) fields.insert(error.field);
      return fields;
    };
    const Range& range = parameter.range;
    const double below = range.low_open ? range.low : std::nextafter(range.low, -kInf);
    const double above = range.high_open ? range.high : std::nextafter(range.high, kInf);
    if (parameter.type == ParameterType::number) {
      EXPECT_TRUE(errors_at(below).contains(std::string(parameter.name)))
          << parameter.name << " = " << below;
      EXPECT_TRUE(errors_at(above).contains(std::string(parameter.name)))
          << parameter.name << " = " << above;
    } else {
      EXPECT_TRUE(errors_at(range.low - 1).contains(std::string(parameter.name))) << parameter.name;
      EXPECT_TRUE(errors_at(range.high + 1).contains(std::string(parameter.name)))
          << parameter.name;
    }
    // An integer's setter takes no NaN (there is no int of it): its callers refuse it first.
    if (parameter.type == ParameterType::integer) {
      PointSpec point = parameter.default_point();
      EXPECT_THROW(parameter.set_number(point, std::numeric_limits<double>::quiet_NaN()),
                   InternalError)
          << parameter.name;
      EXPECT_THROW(parameter.set_number(point, range.low + 0.5), InternalError) << parameter.name;
    } else {
      EXPECT_TRUE(
          errors_at(std::numeric_limits<double>::quiet_NaN()).contains(std::string(parameter.name)))
          << parameter.name;
    }
  }
}

TEST(ParameterRegistry, RangesDescribeThemselvesAsIntervals) {
  EXPECT_EQ((Range{0, true, 10, false}.describe()), "(0, 10]");
  EXPECT_EQ((Range{1e-12, false, 0.1, false}.describe()), "[1e-12, 0.1]");
  EXPECT_EQ((Range{0, false, 1e6, false}.describe()), "[0, 1000000]");
  EXPECT_EQ((Range{0, true, kInf, true}.describe()), "> 0");
}

TEST(EnumNames, AreListedInDeclarationOrderAndParsedBackExactly) {
  EXPECT_EQ(enum_names<ModelKind>(), (std::vector<std::string_view>{"sdp", "bdp", "bikebot"}));
  EXPECT_EQ(enum_names<ControllerKind>(), (std::vector<std::string_view>{"ofc", "pd_delay"}));
  EXPECT_EQ(enum_names<RiderSubject>(),
            (std::vector<std::string_view>{"A", "B", "C", "D", "E", "mean", "mean-sd", "mean+sd"}));
  EXPECT_EQ(parse_enum<ModelKind>("bdp"), ModelKind::bdp);
  EXPECT_EQ(parse_enum<DelayCompensation>("predictive"), DelayCompensation::predictive);
  // No number stands for a name, and the spelling is exact.
  EXPECT_FALSE(parse_enum<ModelKind>("1").has_value());
  EXPECT_FALSE(parse_enum<ModelKind>("SDP").has_value());
  EXPECT_EQ(to_string(static_cast<ModelKind>(3)), nullptr);
}

TEST(Check, ThrowsAnInternalErrorThatNoHandlerOfBadInputCatches) {
  EXPECT_NO_THROW(BIKEOFC_CHECK(1 + 1 == 2, "arithmetic"));
  try {
    BIKEOFC_CHECK(1 + 1 == 3, "arithmetic is broken");
    FAIL() << "no throw";
  } catch (const std::invalid_argument&) {
    FAIL() << "an invariant reads as bad input";
  } catch (const InternalError& error) {
    EXPECT_NE(std::string(error.what())
                  .find("internal error: arithmetic is broken (1 + 1 == 3 is false)"),
              std::string::npos)
        << error.what();
  }
}

TEST(Check, AChoiceSetterGivenNoneOfItsChoicesIsAnInternalError) {
  PointSpec point;
  EXPECT_THROW(find_parameter("model")->set_choice(point, "tricycle"), InternalError);
}

}  // namespace
}  // namespace bikeofc::core
