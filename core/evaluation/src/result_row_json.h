// A results.h row as a JSON object: the results' JSON (numbers to the CSV's six digits) and the
// shard results' (shard_result.h: numbers exact, so that a merge gives one run's digits).
#pragma once

#include <nlohmann/json.hpp>

#include "shr/evaluation/results.h"

namespace shr {

enum class RowNumbers { SixDigits, Exact };

nlohmann::ordered_json result_row_json(const ResultRow& row, RowNumbers numbers);

}  // namespace shr
