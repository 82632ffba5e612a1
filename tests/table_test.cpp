// Tests for the sampled tables: exact samples, the grid's checks, CSV, C header, summaries.
#include "beams/table.hpp"

#include <doctest/doctest.h>
#include <fmt/format.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <regex>
#include <sstream>

#include "beams/analysis.hpp"
#include "beams/error.hpp"
#include "cli_runner.hpp"
#include "output/table_output.hpp"

using namespace beams;
using beams::output::summary_csv;
using beams::output::table_csv;
using beams::output::table_header;

namespace {

rational q(const char* text) {
  return parse_rational(text, "test value");
}

table_code paper_code(int i, ticks t = 1) {
  return {fmt::format("paper:{}", i), code::paper(i, 5, t, t), t, t};
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (std::size_t k = 0; k < line.size(); ++k) {
    char ch = line[k];
    if (quoted && ch == '"' && k + 1 < line.size() && line[k + 1] == '"')
      field += '"', ++k;
    else if (ch == '"')
      quoted = !quoted;
    else if (ch == ',' && !quoted)
      fields.push_back(field), field.clear();
    else
      field += ch;
  }
  fields.push_back(field);
  return fields;
}

/// Random bit strings with at least one 1, runs of several zeros allowed.
std::string random_bits(std::mt19937& rng) {
  std::uniform_int_distribution<int> length(2, 14), bit(0, 2);
  std::string bits;
  int n = length(rng);
  for (int k = 0; k < n; ++k) bits += bit(rng) == 0 ? '0' : '1';
  if (bits.find('1') == std::string::npos) bits[0] = '1';
  return bits;
}

using run_result = beams::testing::cli_outcome;
using beams::testing::run_cli;

/// The arrays of a generated header: name -> values, with the declared length checked.
std::map<std::string, std::vector<double>> header_arrays(const std::string& header) {
  std::map<std::string, std::vector<double>> arrays;
  std::regex declaration(R"(static const double (\w+)\[(\d+)\][^=]*= \{([^}]*)\};)");
  for (auto it = std::sregex_iterator(header.begin(), header.end(), declaration);
       it != std::sregex_iterator(); ++it) {
    std::vector<double> values;
    std::istringstream body((*it)[3].str());
    for (std::string item; std::getline(body, item, ',');)
      if (item.find_first_not_of(" \n") != std::string::npos) values.push_back(std::stod(item));
    CHECK_MESSAGE(values.size() == std::stoul((*it)[2].str()), (*it)[1].str());
    arrays[(*it)[1].str()] = values;
  }
  return arrays;
}

}  // namespace

TEST_SUITE("table") {
  TEST_CASE("the grid runs from --from by --step up to --to, exactly") {
    std::vector<rational> w = table_windows(q("1/2"), q("3"), q("1/2"));
    REQUIRE(w.size() == 6);
    CHECK(w.front() == q("1/2"));
    CHECK(w.back() == q("3"));
    std::vector<rational> off_grid = table_windows(q("1"), q("2"), q("0.3"));
    REQUIRE(off_grid.size() == 4);
    CHECK(off_grid[3] == q("19/10"));
    CHECK(table_windows(q("5/3"), q("5/3"), q("1")).size() == 1);
  }

  TEST_CASE("bad grids are input errors naming the input") {
    auto message = [](const char* from, const char* to, const char* step) {
      try {
        table_windows(q(from), q(to), q(step));
      } catch (const input_error& e) {
        return std::string(e.what());
      }
      return std::string("no error");
    };
    CHECK(message("1", "2", "0").find("step '0'") != std::string::npos);
    CHECK(message("1", "2", "-1/2").find("step '-1/2'") != std::string::npos);
    CHECK(message("3", "2", "1").find("from 3 is above to 2") != std::string::npos);
    CHECK(message("0", "2", "1").find("from '0'") != std::string::npos);
    CHECK(message("1", "10000000", "1").find("more than 1000000") != std::string::npos);
    CHECK(message("1", "1000000", "1") == "no error");
    CHECK_THROWS_AS(sample_table({}, q("1"), q("2"), q("1")), input_error);
  }

  TEST_CASE("samples equal curve_value and analyze_window exactly, report codes and random codes") {
    std::vector<table_code> codes;
    for (int i = 1; i <= 5; ++i) codes.push_back(paper_code(i));
    std::mt19937 rng(20240611);
    std::uniform_int_distribution<int> duration(1, 4);
    for (int k = 0; k < 12; ++k) {
      std::string bits = random_bits(rng);
      ticks t1 = duration(rng), t0 = duration(rng);
      codes.push_back({bits, code::from_bits(bits, t1, t0), t1, t0});
    }
    const rational from = q("1/7"), to = q("30"), step = q("3/7");
    variance_table table = sample_table(codes, from, to, step);
    REQUIRE(table.columns.size() == codes.size());
    for (const table_column& column : table.columns) {
      variance_curve curve = compute_curve(column.source.value, from, to);
      REQUIRE(column.variance.size() == table.windows.size());
      CHECK(column.bound == variance_bound(column.source.value));
      for (std::size_t k = 0; k < table.windows.size(); ++k) {
        const rational& w = table.windows[k];
        CHECK_MESSAGE(column.variance[k] == curve_value(curve, w), column.source.name,
                      " W=", to_string(w));
        window_analysis a = analyze_window(column.source.value, w);
        CHECK_MESSAGE(column.variance[k] == a.moments.var_error, column.source.name,
                      " W=", to_string(w));
        CHECK(column.p_detect[k] == a.p_detect);
      }
    }
  }

  TEST_CASE("ranges longer than a period above the longest gap use the period, still exactly") {
    std::vector<table_code> codes{paper_code(2),
                                  {"1100100", code::from_bits("1100100", 2, 3), 2, 3}};
    // 1 to 30001 ticks: far more than max_curve_periods periods of the 12-tick code.
    variance_table table = sample_table(codes, q("1/3"), q("30001"), q("997/3"));
    for (const table_column& column : table.columns)
      for (std::size_t k = 0; k < table.windows.size(); k += 7) {
        window_analysis a = analyze_window(column.source.value, table.windows[k]);
        CHECK_MESSAGE(column.variance[k] == a.moments.var_error, column.source.name,
                      " W=", to_string(table.windows[k]));
      }
  }

  TEST_CASE("CSV: comment lines, a header row, one row per code and window with exact values") {
    std::vector<table_code> codes{paper_code(1, 308), paper_code(4, 308)};
    table_units units{q("0.1"), q("99840")};
    variance_table table = sample_table(codes, q("308"), q("4004"), q("77"), units);
    REQUIRE(table.windows.size() == 49);
    std::vector<std::string> lines = lines_of(table_csv(table));
    std::size_t comments = 0;
    while (comments < lines.size() && lines[comments].starts_with("#")) ++comments;
    CHECK(lines[0].find("sigma^2") != std::string::npos);
    bool says_sqrt = false;
    for (std::size_t k = 0; k < comments; ++k)
      says_sqrt |= lines[k].find("irrational") != std::string::npos;
    CHECK(says_sqrt);
    REQUIRE(lines.size() == comments + 1 + 2 * 49);
    std::vector<std::string> header = split_csv(lines[comments]);
    CHECK(header[0] == "code");
    CHECK(header[4] == "sigma2_ticks2");
    CHECK(header[9] == "sigma2_deg2");
    const rational deg = q("3/8320");  // 360 * 0.1 / 99840
    for (std::size_t c = 0; c < 2; ++c)
      for (std::size_t k = 0; k < 49; ++k) {
        std::vector<std::string> row = split_csv(lines[comments + 1 + c * 49 + k]);
        REQUIRE(row.size() == header.size());
        CHECK(row[0] == codes[c].name);
        CHECK(row[1] == codes[c].value.bits());
        CHECK(q(row[2].c_str()) == table.windows[k]);
        CHECK(row[4] == to_string(table.columns[c].variance[k]));
        CHECK(std::stod(row[6]) ==
              doctest::Approx(std::sqrt(to_double(table.columns[c].variance[k]))));
        CHECK(q(row[7].c_str()) == table.windows[k] * deg);
        CHECK(q(row[9].c_str()) == table.columns[c].variance[k] * deg * deg);
      }
  }

  TEST_CASE(
      "C header: W, sigma2 and sigma arrays of the grid's length, in degrees, with the codes "
      "recorded") {
    std::vector<table_code> codes;
    for (int i = 1; i <= 3; ++i) codes.push_back(paper_code(i, 308));
    table_units units{q("0.1"), q("99840")};
    variance_table table = sample_table(codes, q("308"), q("4004"), q("77"), units);
    std::string header = table_header(table, "robot");
    CHECK(header.find("#ifndef ROBOT_TABLE_H") != std::string::npos);
    CHECK(header.find("#define ROBOT_TABLE_SAMPLES 49") != std::string::npos);
    CHECK(header.find("101111111110") != std::string::npos);  // the bits of code 1
    CHECK(header.find("t1 = 308, t0 = 308") != std::string::npos);
    CHECK(header.find("irrational") != std::string::npos);
    CHECK(header.find("bound") != std::string::npos);
    std::map<std::string, std::vector<double>> arrays = header_arrays(header);
    CHECK(arrays.size() == 1 + 2 * codes.size());
    REQUIRE(arrays.count("robot_window_deg"));
    const rational deg = q("3/8320");
    for (std::size_t k = 0; k < 49; ++k)
      CHECK(arrays["robot_window_deg"][k] == to_double(table.windows[k] * deg));
    for (std::size_t i = 0; i < codes.size(); ++i) {
      const auto& sigma2 = arrays[fmt::format("robot_sigma2_{}", i)];
      const auto& sigma = arrays[fmt::format("robot_sigma_{}", i)];
      REQUIRE(sigma2.size() == 49);
      REQUIRE(sigma.size() == 49);
      for (std::size_t k = 0; k < 49; ++k) {
        CHECK(sigma2[k] == to_double(table.columns[i].variance[k] * deg * deg));
        CHECK(sigma[k] == doctest::Approx(std::sqrt(sigma2[k])).epsilon(1e-15));
      }
    }
    // sigma stays below the bound, which is the report's Table 1 value 0.0185 deg once rounded.
    double bound_deg = std::sqrt(to_double(variance_bound(codes[0].value) * deg * deg));
    CHECK(std::round(bound_deg * 1e4) / 1e4 == 0.0185);
    for (std::size_t i = 0; i < codes.size(); ++i)
      for (double s : arrays[fmt::format("robot_sigma_{}", i)]) CHECK(s <= bound_deg * (1 + 1e-15));
    CHECK_THROWS_AS(table_header(table, "9lives"), input_error);
    CHECK_THROWS_AS(table_header(table, "a-b"), input_error);
  }

  TEST_CASE("without turret period: microseconds; without units: ticks") {
    std::vector<table_code> codes{paper_code(5, 308)};
    variance_table us = sample_table(codes, q("308"), q("616"), q("154"), {q("0.1"), std::nullopt});
    CHECK(header_arrays(table_header(us)).count("beams_window_us") == 1);
    CHECK(table_csv(us).find("sigma2_us2") != std::string::npos);
    variance_table ticks_only = sample_table(codes, q("308"), q("616"), q("154"));
    CHECK(header_arrays(table_header(ticks_only)).count("beams_window_ticks") == 1);
  }

  TEST_CASE("summaries equal score_code over one period above the longest gap") {
    std::vector<table_code> codes;
    for (int i = 1; i <= 5; ++i) codes.push_back(paper_code(i));
    codes.push_back({"110100111", code::from_bits("110100111", 3, 2), 3, 2});
    std::vector<code_summary> summaries = summarize_codes(codes, std::nullopt, std::nullopt);
    REQUIRE(summaries.size() == codes.size());
    for (const code_summary& s : summaries) {
      code_score score = score_code(s.source.value);
      CHECK(s.worst.exact);
      CHECK(s.worst.value == score.worst);
      CHECK(s.mean.exact);
      CHECK(s.mean.value == score.mean);
      CHECK(s.from == rational(s.source.value.longest_gap()));
    }
    // The report codes reach the bound 1/36 and average below it.
    for (int i = 0; i < 5; ++i) {
      CHECK(summaries[i].worst.value == exact_real(q("1/36")));
      CHECK(summaries[i].mean.value < q("1/36"));
    }
    std::vector<std::string> lines = lines_of(summary_csv(summaries));
    std::size_t comments = 0;
    while (lines[comments].starts_with("#")) ++comments;
    REQUIRE(lines.size() == comments + 1 + codes.size());
    std::vector<std::string> header = split_csv(lines[comments]);
    std::vector<std::string> first = split_csv(lines[comments + 1]);
    REQUIRE(first.size() == header.size());
    CHECK(first[0] == "paper:1");
    CHECK(first[10] == "1/36");
    CHECK(first[15] == to_string(summaries[0].mean.value));
  }

  TEST_CASE(
      "the table subcommand prints what the library writes and refuses bad input with status 2") {
    run_result csv =
        run_cli("table --code paper:1 --code 1101 --t1 2 --t0 3 --from 1/2 --to 9 --step 1/2");
    REQUIRE(csv.status == 0);
    std::vector<table_code> codes{{"paper:1", code::parse("paper:1", 2, 3), 2, 3},
                                  {"1101", code::parse("1101", 2, 3), 2, 3}};
    CHECK(csv.output == table_csv(sample_table(codes, q("1/2"), q("9"), q("1/2"))));

    run_result header = run_cli(
        "table --code paper:2 --t1 308 --t0 308 --from 308 --to 4004 --step 77 --format header "
        "--tick-us 0.1 --turret-period-us 99840");
    REQUIRE(header.status == 0);
    CHECK(header_arrays(header.output).at("beams_sigma2_0").size() == 49);

    run_result summary = run_cli("table --summary --code paper:3 --t1 1 --t0 1");
    REQUIRE(summary.status == 0);
    CHECK(summary.output.find("paper:3,111011111110") != std::string::npos);

    struct bad {
      const char* arguments;
      const char* names;
    };
    for (bad b : {bad{"--code paper:1 --from 1 --to 2 --step 0", "--step '0'"},
                  bad{"--code paper:1 --from 3 --to 2 --step 1", "--from 3"},
                  bad{"--code paper:1 --from 1 --to 2000000 --step 1", "more than 1000000"},
                  bad{"--code paper:1 --from 1 --to 2 --step 1 --format xml", "--format 'xml'"},
                  bad{"--code paper:1 --from 1 --to 2", "--step"},
                  bad{"--code 000 --from 1 --to 2 --step 1", "'000'"},
                  bad{"--code paper:1 --from x --to 2 --step 1", "--from 'x'"},
                  bad{"--code paper:1 --from 1 --to 2 --step 1 --format header --prefix 1x",
                      "--prefix '1x'"},
                  bad{"--code paper:1 --from 1 --to 2 --step 1 --bogus", "bogus"}}) {
      run_result r = run_cli(fmt::format("table {}", b.arguments));
      CHECK_MESSAGE(r.status == 2, b.arguments);
      CHECK_MESSAGE(r.output.find(b.names) != std::string::npos, b.arguments, " -> ", r.output);
      CHECK_MESSAGE(r.output.starts_with("beams-design: error: "), r.output);
    }
  }
}
