#include "batch/batch_items.h"

#include <csv.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/errors.h"
#include "primitives/primitives.h"

namespace sdm {
namespace {

namespace fs = std::filesystem;

// A target or feature path from a manifest, as the fit opens it: relative to the manifest's
// folder, unless it is absolute or a primitive spec that names no file there.
std::string resolvedPath(const fs::path& folder, const std::string& text) {
  if (text.empty() || fs::path(text).is_absolute()) return text;
  const fs::path beside = folder / text;
  if (looksLikePrimitiveSpec(text) && !fs::exists(beside)) return text;
  return beside.lexically_normal().string();
}

// The default name: the file name without its extension; a primitive spec with ':' made '-'.
std::string nameOf(const std::string& target) {
  std::string name = fs::path(target).stem().string();
  if (name.empty()) name = target;
  for (char& c : name)
    if (c == ':' || c == ',' || c == '=' || c == ' ') c = '-';
  return name;
}

std::uint64_t parseSeed(const std::string& text, const std::string& where) {
  std::uint64_t seed = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), seed);
  if (error != std::errc() || end != text.data() + text.size())
    throw InputError(where + ": seed '" + text + "' is not a whole number from 0 to 18446744073709551615");
  return seed;
}

struct Row {
  std::map<std::string, std::string> fields;
  std::string where;
};

BatchItem itemOf(const Row& row, const fs::path& folder) {
  BatchItem item;
  for (const auto& [column, value] : row.fields) {
    if (column == "target") item.target = resolvedPath(folder, value), item.listedTarget = value;
    else if (column == "name") item.name = value;
    else if (column == "features") item.features = resolvedPath(folder, value), item.listedFeatures = value;
    else if (column == "seed") { if (!value.empty()) item.seed = parseSeed(value, row.where); }
    else throw InputError(row.where + ": unknown column '" + column + "' (target, name, features, seed)");
  }
  if (item.target.empty()) throw InputError(row.where + ": no target");
  if (item.name.empty()) item.name = nameOf(item.listedTarget);
  return item;
}

// libcsv's callbacks: fields of the current record, then the record's end.
struct CsvState {
  std::vector<std::string> record;
  std::vector<std::vector<std::string>> records;
};
void onField(void* text, std::size_t length, void* state) {
  static_cast<CsvState*>(state)->record.emplace_back(static_cast<const char*>(text), length);
}
void onRecord(int, void* state) {
  auto* s = static_cast<CsvState*>(state);
  s->records.push_back(std::move(s->record));
  s->record.clear();
}

std::vector<Row> csvRows(const std::string& bytes, const std::string& path) {
  csv_parser parser;
  if (csv_init(&parser, CSV_STRICT | CSV_STRICT_FINI | CSV_APPEND_NULL | CSV_EMPTY_IS_NULL) != 0)
    throw InputError(path + ": cannot start the CSV parser");
  CsvState state;
  const std::size_t parsed = csv_parse(&parser, bytes.data(), bytes.size(), onField, onRecord, &state);
  const bool failed = parsed != bytes.size() || csv_fini(&parser, onField, onRecord, &state) != 0;
  const std::string error = csv_strerror(csv_error(&parser));
  csv_free(&parser);
  if (failed) throw InputError(path + ": malformed CSV after row " + std::to_string(state.records.size()) + " (" + error + ")");
  std::erase_if(state.records, [](const std::vector<std::string>& r) { return r.size() == 1 && r[0].empty(); });
  if (state.records.empty()) throw InputError(path + ": empty manifest (a header row with 'target', then one row per item)");
  const std::vector<std::string>& header = state.records.front();
  std::vector<Row> rows;
  for (std::size_t r = 1; r < state.records.size(); ++r) {
    const std::vector<std::string>& record = state.records[r];
    Row row;
    row.where = path + " row " + std::to_string(r + 1);
    if (record.size() > header.size())
      throw InputError(row.where + ": " + std::to_string(record.size()) + " fields, but the header has " + std::to_string(header.size()));
    for (std::size_t c = 0; c < record.size(); ++c) row.fields[header[c]] = record[c];
    for (std::size_t c = record.size(); c < header.size(); ++c) row.fields[header[c]] = "";
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<Row> jsonRows(const std::string& bytes, const std::string& path) {
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(bytes);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path + ": malformed JSON at byte " + std::to_string(e.byte));
  }
  const nlohmann::json& list = document.is_object() && document.contains("items") ? document["items"] : document;
  if (!list.is_array()) throw InputError(path + ": expected a list of items, or an object with \"items\"");
  std::vector<Row> rows;
  for (std::size_t i = 0; i < list.size(); ++i) {
    Row row;
    row.where = path + " item " + std::to_string(i);
    if (!list[i].is_object()) throw InputError(row.where + ": not an object");
    for (const auto& [key, value] : list[i].items()) {
      if (value.is_string()) row.fields[key] = value.get<std::string>();
      else if (key == "seed" && value.is_number_unsigned()) row.fields[key] = std::to_string(value.get<std::uint64_t>());
      else throw InputError(row.where + ": '" + key + "' must be a " + (key == "seed" ? "whole number" : "string"));
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

std::vector<BatchItem> readManifest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the manifest");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string bytes = buffer.str();
  const std::string extension = fs::path(path).extension().string();
  std::vector<Row> rows;
  if (extension == ".csv") rows = csvRows(bytes, path);
  else if (extension == ".json") rows = jsonRows(bytes, path);
  else throw InputError(path + ": a manifest is .csv or .json");
  if (rows.empty()) throw InputError(path + ": the manifest lists no items");
  const fs::path folder = fs::path(path).parent_path();
  std::vector<BatchItem> items;
  for (const Row& row : rows) {
    items.push_back(itemOf(row, folder));
    items.back().index = items.size() - 1;
  }
  checkItemNames(items, path);
  return items;
}

std::vector<BatchItem> itemsFromTargets(std::span<const std::string> targets) {
  std::vector<BatchItem> items;
  for (const std::string& target : targets) {
    BatchItem item;
    item.index = items.size();
    item.target = item.listedTarget = target;
    item.name = nameOf(target);
    items.push_back(std::move(item));
  }
  checkItemNames(items, "sdm batch");
  return items;
}

void checkItemNames(std::span<const BatchItem> items, const std::string& where) {
  std::map<std::string, std::size_t> seen;
  for (const BatchItem& item : items) {
    const bool plain = !item.name.empty() && item.name[0] != '.' &&
                       std::all_of(item.name.begin(), item.name.end(), [](char c) {
                         return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-' || c == '+';
                       });
    if (!plain)
      throw InputError(where + ": item " + std::to_string(item.index) + " has the name '" + item.name +
                       "', which is not a plain file name (letters, digits, . _ - +, not starting with a dot)");
    if (item.name == "summary" || item.name.rfind("summary.", 0) == 0)
      throw InputError(where + ": item " + std::to_string(item.index) + " is named '" + item.name +
                       "', which the batch's own summary files use (give it another name in a manifest)");
    const auto [at, fresh] = seen.emplace(item.name, item.index);
    if (!fresh)
      throw InputError(where + ": items " + std::to_string(at->second) + " and " + std::to_string(item.index) +
                       " are both named '" + item.name + "' (give them names in a manifest)");
  }
}

}  // namespace sdm
