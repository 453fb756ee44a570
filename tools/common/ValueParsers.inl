#pragma once
// Template part of common/ValueParsers.h.
namespace camctl::cli {

template <std::size_t N>
std::array<double, N> parseNumbers(std::string_view option, std::string_view text) {
  const std::vector<double> values = parseNumberList(option, text);
  if (values.size() != N)
    badValue(option, text, "expected " + std::to_string(N) + " comma-separated numbers");
  std::array<double, N> result{};
  for (std::size_t i = 0; i < N; ++i) result[i] = values[i];
  return result;
}

}  // namespace camctl::cli
