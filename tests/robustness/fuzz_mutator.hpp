// Seeded, reproducible byte mutations for the bounded fuzzing harnesses (the brief: a seeded
// random harness where libFuzzer is not used). Each harness prints its execution count, so
// CI reports how much was tried; a crash or a sanitizer report fails the run.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <string_view>
#include <vector>

namespace fuzz {

struct Options {
  std::uint64_t seed = 1;
  long executions = 1000;
  std::vector<std::string> inputs;  // the positional arguments: the FMUs of the corpus
};

// [--seed N] [--executions N] INPUT...  in any order; anything else ends the program with
// the usage line (status 2), so a mistyped option never runs a different campaign.
inline Options parseOptions(int argc, char** argv, const char* usage) {
  const auto refuse = [&](const std::string& why) {
    std::fprintf(stderr, "%s: %s\nusage: %s\n", argv[0], why.c_str(), usage);
    std::exit(2);
  };
  const auto number = [&](int i) {
    if (i + 1 >= argc) refuse(std::string(argv[i]) + " needs a value");
    char* end = nullptr;
    const long long value = std::strtoll(argv[i + 1], &end, 10);
    if (end == argv[i + 1] || *end != '\0' || value < 0) refuse(std::string(argv[i]) + ": not a count: " + argv[i + 1]);
    return value;
  };
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--seed") o.seed = static_cast<std::uint64_t>(number(i++));
    else if (arg == "--executions") o.executions = static_cast<long>(number(i++));
    else if (arg.rfind("--", 0) == 0) refuse("unknown option " + arg);
    else o.inputs.push_back(arg);
  }
  if (o.inputs.empty()) refuse("no input given");
  return o;
}

class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : random_(seed) {}

  std::size_t below(std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(random_); }
  double uniform() { return std::uniform_real_distribution<double>(0.0, 1.0)(random_); }
  std::mt19937_64& engine() { return random_; }

  // One to four of: flip a bit, set a random byte, insert or delete a run, duplicate a
  // chunk, truncate, splice in a token that parsers find interesting.
  std::string mutate(std::string data) {
    static const std::vector<std::string_view> tokens{
        "<", ">", "\"", "&", "&amp;", "&#0;", "<!DOCTYPE x [<!ENTITY e \"eeeeeeee\">]>", "&e;", "]]>", "<![CDATA[",
        "valueReference=\"4294967295\"", "valueReference=\"-1\"", "start=\"nan\"", "start=\"1e999\"", "index=\"0\"",
        "index=\"99999\"", "dependencies=\"1 2 3\"", "causality=\"input\"", "variability=\"constant\"", "\xff\xfe",
        "<ScalarVariable name=\"x\" valueReference=\"0\"><Real/></ScalarVariable>", "../", "/", "\\", "\0"};
    const std::size_t rounds = 1 + below(4);
    for (std::size_t r = 0; r < rounds; ++r) {
      const std::size_t at = below(data.size() + 1);
      switch (below(7)) {
        case 0:
          if (!data.empty()) data[below(data.size())] ^= static_cast<char>(1u << below(8));
          break;
        case 1:
          if (!data.empty()) data[below(data.size())] = static_cast<char>(below(256));
          break;
        case 2: data.insert(at, std::string(1 + below(16), static_cast<char>(below(256)))); break;
        case 3: data.erase(at, below(64)); break;
        case 4: {
          const std::size_t from = below(data.size() + 1);
          data.insert(at, data.substr(from, below(256)));
          break;
        }
        case 5: data.resize(below(data.size() + 1)); break;
        default: {
          const std::string_view t = tokens[below(tokens.size())];
          data.insert(at, t.data(), t.size());
        }
      }
    }
    return data;
  }

 private:
  std::mt19937_64 random_;
};

}  // namespace fuzz
