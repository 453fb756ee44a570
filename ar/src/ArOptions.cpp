#include "camctl/ar/ArOptions.h"

namespace camctl::ar {

const char* balanceName(BalanceMode mode) {
  switch (mode) {
    case BalanceMode::Rbf:
      return "rbf";
    case BalanceMode::Affine:
      return "affine";
    case BalanceMode::None:
      return "none";
  }
  return "?";
}

}  // namespace camctl::ar
