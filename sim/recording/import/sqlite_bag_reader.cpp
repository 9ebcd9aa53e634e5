#include "sim/recording/import/sqlite_bag_reader.h"

#include <sqlite3.h>

#include <filesystem>
#include <memory>

#include "sim/core/error.h"

namespace millimap {
namespace {

using Statement = std::unique_ptr<sqlite3_stmt, decltype(&sqlite3_finalize)>;

std::string Text(sqlite3_stmt* s, int column) {
  const unsigned char* text = sqlite3_column_text(s, column);
  return text ? reinterpret_cast<const char*>(text) : "";
}

}  // namespace

SqliteBagReader::SqliteBagReader(const std::string& path) : path_(path) {
  std::error_code ec;
  RequireInput(std::filesystem::is_regular_file(path, ec), path, "cannot open file (missing?)");
  // sqlite3_open_v2 allocates the handle even when it fails; a constructor that throws runs no
  // destructor, so every failure below closes it first.
  try {
    ListTopics();
  } catch (...) {
    sqlite3_close(db_);
    throw;
  }
}

void SqliteBagReader::ListTopics() {
  if (sqlite3_open_v2(path_.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    Fail("cannot open as SQLite");
  }
  sqlite3_stmt* raw = nullptr;
  const char* sql =
      "SELECT t.id, t.name, t.type, t.serialization_format, COUNT(m.id), "
      "MIN(m.timestamp), MAX(m.timestamp) FROM topics t LEFT JOIN messages m "
      "ON m.topic_id = t.id GROUP BY t.id ORDER BY t.name";
  if (sqlite3_prepare_v2(db_, sql, -1, &raw, nullptr) != SQLITE_OK) {
    Fail("not a rosbag2 SQLite bag (expected tables 'topics' and 'messages')");
  }
  Statement statement(raw, sqlite3_finalize);
  int rc;
  while ((rc = sqlite3_step(raw)) == SQLITE_ROW) {
    Topic t;
    t.id = sqlite3_column_int64(raw, 0);
    t.name = Text(raw, 1);
    t.type = Text(raw, 2);
    t.serialization_format = Text(raw, 3);
    t.messages = static_cast<uint64_t>(sqlite3_column_int64(raw, 4));
    t.first_ns = sqlite3_column_int64(raw, 5);
    t.last_ns = sqlite3_column_int64(raw, 6);
    topics_.push_back(t);
  }
  if (rc != SQLITE_DONE) Fail("cannot list its topics");
}

SqliteBagReader::~SqliteBagReader() { sqlite3_close(db_); }

void SqliteBagReader::Fail(const std::string& what) const {
  ThrowInputError(path_, what + " (sqlite: " + (db_ ? sqlite3_errmsg(db_) : "out of memory") +
                             ")");
}

bool SqliteBagReader::Read(const std::vector<int64_t>& topic_ids, bool salvage,
                           const std::function<bool(const Row&)>& visit, std::string* damage) {
  if (topic_ids.empty()) return true;
  std::string ids;
  for (int64_t id : topic_ids) ids += (ids.empty() ? "" : ",") + std::to_string(id);
  // Salvage reads in storage order, which needs no sort of the whole table first.
  const std::string sql = "SELECT id, topic_id, timestamp, data FROM messages WHERE topic_id IN (" +
                          ids + ")" + (salvage ? " ORDER BY id" : " ORDER BY timestamp, id");
  sqlite3_stmt* raw = nullptr;
  if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &raw, nullptr) != SQLITE_OK) {
    Fail("cannot read its messages");
  }
  Statement statement(raw, sqlite3_finalize);
  int rc;
  int64_t last_id = 0;
  while ((rc = sqlite3_step(raw)) == SQLITE_ROW) {
    Row row;
    row.id = last_id = sqlite3_column_int64(raw, 0);
    row.topic_id = sqlite3_column_int64(raw, 1);
    row.timestamp_ns = sqlite3_column_int64(raw, 2);
    const void* blob = sqlite3_column_blob(raw, 3);
    row.data.assign(static_cast<const char*>(blob), blob ? sqlite3_column_bytes(raw, 3) : 0);
    if (!visit(row)) return true;
  }
  if (rc == SQLITE_DONE) return true;
  const std::string where = "messages after row id " + std::to_string(last_id);
  if (!salvage) Fail("cannot read the " + where + " (damaged or cut short)");
  if (damage) *damage = path_ + ": " + where + ": " + sqlite3_errmsg(db_);
  return false;
}

}  // namespace millimap
