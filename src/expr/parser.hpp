#pragma once
// The grammar of expressions (see expression.hpp): text to a folded syntax tree.
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "syntax_tree.hpp"

namespace particula::expr::detail {

/// The tree of `text`, whose names are `variables` (by index), then `constants`, then pi and e.
/// Throws ExpressionError naming the column of the first mistake.
NodePtr parse_tree(std::string_view text, const std::vector<std::string> &variables,
                   const std::map<std::string, Real> &constants);

} // namespace particula::expr::detail
