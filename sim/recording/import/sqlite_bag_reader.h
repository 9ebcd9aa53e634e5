#pragma once
// The SQLite storage of ROS 2 bags (rosbag2_storage_sqlite3, the default before Iron), through
// Debian's libsqlite3: a .db3 file with the tables
//   topics(id INTEGER PRIMARY KEY, name TEXT, type TEXT, serialization_format TEXT, ...)
//   messages(id INTEGER PRIMARY KEY, topic_id INTEGER, timestamp INTEGER (ns), data BLOB)
// Messages are read in timestamp order (then id). Refused with an InputError naming the file:
// a file that is not a SQLite database or lacks these tables, a database SQLite finds
// malformed (a file cut short); with `salvage`, the rows before the damage are read (in id
// order, as stored) and the read stops there.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

struct sqlite3;

namespace millimap {

class SqliteBagReader {
 public:
  struct Topic {
    int64_t id = 0;
    std::string name, type, serialization_format;
    uint64_t messages = 0;
    int64_t first_ns = 0, last_ns = 0;
  };
  struct Row {
    int64_t id = 0;
    int64_t topic_id = 0;
    int64_t timestamp_ns = 0;
    std::string data;
  };

  explicit SqliteBagReader(const std::string& path);
  ~SqliteBagReader();
  SqliteBagReader(const SqliteBagReader&) = delete;
  SqliteBagReader& operator=(const SqliteBagReader&) = delete;

  const std::vector<Topic>& topics() const { return topics_; }
  const std::string& path() const { return path_; }

  // Rows of `topic_ids` until `visit` returns false. Returns false when the read stopped at
  // damage (salvage only; `damage` says where).
  bool Read(const std::vector<int64_t>& topic_ids, bool salvage,
            const std::function<bool(const Row&)>& visit, std::string* damage);

 private:
  void ListTopics();  // opens db_ and reads the topics table
  [[noreturn]] void Fail(const std::string& what) const;

  std::string path_;
  sqlite3* db_ = nullptr;
  std::vector<Topic> topics_;
};

}  // namespace millimap
