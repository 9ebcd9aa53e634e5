#include "sim/recording/import/ros2_bag_source.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "sim/core/atomic_file.h"
#include "sim/core/config_node.h"
#include "sim/core/error.h"
#include "sim/recording/import/decompression.h"
#include "sim/recording/import/mcap_reader.h"
#include "sim/recording/import/ros2_messages.h"
#include "sim/recording/import/sqlite_bag_reader.h"
#include "sim/recording/record_codec.h"

namespace millimap {
namespace fs = std::filesystem;
namespace {

// What metadata.yaml says (or what a lone file implies).
struct BagLayout {
  Ros2Storage storage = Ros2Storage::kMcap;
  std::vector<std::string> files;
  bool file_zstd = false;     // compression_mode FILE: each file is one zstd frame
  bool message_zstd = false;  // compression_mode MESSAGE: each message's data is
};

Ros2Storage StorageOfIdentifier(const std::string& id, const ConfigNode& node) {
  if (id == "mcap") return Ros2Storage::kMcap;
  if (id == "sqlite3") return Ros2Storage::kSqlite;
  node.Fail("storage '" + id + "', expected mcap or sqlite3");
}

BagLayout ReadLayout(const std::string& path, Ros2Storage expected) {
  BagLayout layout;
  if (!fs::is_directory(path)) {
    const std::string ext = fs::path(path).extension().string();
    RequireInput(fs::exists(path), path, "cannot open file (missing?)");
    layout.storage = ext == ".db3" ? Ros2Storage::kSqlite : Ros2Storage::kMcap;
    layout.files.push_back(path);
  } else {
    const std::string metadata = path + "/metadata.yaml";
    RequireInput(fs::exists(metadata), path,
                 "a ROS 2 bag folder holds metadata.yaml; this one has none");
    const ConfigNode root = ConfigNode::LoadFile(metadata);
    const ConfigNode info = root["rosbag2_bagfile_information"];
    info.RequireMap();
    layout.storage = StorageOfIdentifier(info.Require<std::string>("storage_identifier"),
                                         info["storage_identifier"]);
    const ConfigNode files = info["relative_file_paths"];
    files.RequireSequence();
    for (size_t i = 0; i < files.size(); ++i) {
      layout.files.push_back(path + "/" + files.At(i).As<std::string>());
    }
    const std::string format = info.Get<std::string>("compression_format", "");
    const std::string mode = info.Get<std::string>("compression_mode", "");
    if (!format.empty() || (!mode.empty() && mode != "NONE")) {
      if (format != "zstd") info["compression_format"].Fail("expected zstd (or none)");
      if (mode != "FILE" && mode != "MESSAGE") {
        info["compression_mode"].Fail("expected FILE or MESSAGE with zstd");
      }
      layout.file_zstd = mode == "FILE";
      layout.message_zstd = mode == "MESSAGE";
    }
    RequireInput(!layout.files.empty(), metadata, "key 'relative_file_paths': no files");
  }
  RequireInput(layout.storage == expected, path,
               std::string("is a ROS 2 bag in ") + ToString(layout.storage) + " storage, not " +
                   ToString(expected) + " (import " +
                   (layout.storage == Ros2Storage::kMcap ? "mcap" : "db3") + " reads it)");
  return layout;
}

// A zstd-compressed split file, decompressed beside the system's temporary files while read.
class PlainFile {
 public:
  PlainFile(const std::string& path, bool zstd) : path_(path) {
    if (!zstd) return;
    const std::string bytes = ReadWholeFile(path);
    const Decompressed d = Decompress("zstd", bytes.data(), bytes.size(), 0, path);
    fs::path name = fs::path(path).filename();
    name.replace_extension();  // "bag_0.db3.zstd" -> "bag_0.db3"
    temporary_ = (fs::temp_directory_path() /
                  ("millimap-" + std::to_string(std::hash<std::string>{}(path)) + "-" +
                   name.string()))
                     .string();
    WriteFileAtomic(temporary_, d.bytes);
    path_ = temporary_;
  }
  ~PlainFile() {
    std::error_code ec;
    if (!temporary_.empty()) fs::remove(temporary_, ec);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_, temporary_;
};

class Ros2BagSource : public RosBagSource {
 public:
  Ros2BagSource(const std::string& path, Ros2Storage storage)
      : path_(path), layout_(ReadLayout(path, storage)) {}

  const std::string& path() const override { return path_; }
  std::string kind() const override {
    return layout_.storage == Ros2Storage::kMcap ? "ros2 mcap" : "ros2 sqlite";
  }

  std::vector<RosTopic> Topics() const override {
    std::map<std::string, RosTopic> topics;
    auto add = [&](const std::string& name, const std::string& type, uint64_t count,
                   double first, double last) {
      RosTopic& t = topics[name];
      t.first_time = t.messages == 0 ? first : std::min(t.first_time, first);
      t.last_time = t.messages == 0 ? last : std::max(t.last_time, last);
      t.name = name;
      t.type = type;
      t.messages += count;
    };
    for (const std::string& file : layout_.files) {
      const PlainFile plain(file, layout_.file_zstd);
      if (layout_.storage == Ros2Storage::kSqlite) {
        const SqliteBagReader reader(plain.path());
        for (const SqliteBagReader::Topic& t : reader.topics()) {
          add(t.name, NormaliseRosType(t.type), t.messages, t.first_ns * 1e-9, t.last_ns * 1e-9);
        }
        continue;
      }
      // The listing takes what can be read; Read() then refuses damage unless salvaging.
      McapReader reader(plain.path());
      reader.Scan(true, [&](const McapMessage& m) {
        const McapChannel& channel = reader.channels().at(m.channel_id);
        const double time = m.log_time * 1e-9;
        add(channel.topic, TypeOf(reader, channel), 1, time, time);
        return true;
      });
      for (const auto& [id, channel] : reader.channels()) {  // declared, even if unreadable
        if (!topics.count(channel.topic)) add(channel.topic, TypeOf(reader, channel), 0, 0, 0);
      }
    }
    std::vector<RosTopic> out;
    for (auto& [name, topic] : topics) out.push_back(topic);
    return out;
  }

  RosReadStats Read(const std::vector<std::string>& topics, bool salvage,
                    const std::function<bool(const RosBagMessage&)>& visit) override {
    RosReadStats stats;
    if (topics.empty()) return stats;
    auto drop = [&](const std::string& why) {
      if (!salvage) throw InputError(why);
      if (stats.first_drop.empty()) stats.first_drop = why;
      ++stats.dropped;
    };
    const uint64_t storage_dropped = ForEachRaw(topics, salvage, [&](const RawMessage& m) {
      try {
        RequireInput(m.encoding == "cdr", m.where,
                     "topic " + m.topic + ": message encoding '" + m.encoding + "', expected cdr");
        std::string data = m.data;
        if (layout_.message_zstd) {
          data = Decompress("zstd", m.data.data(), m.data.size(), 0, m.where).bytes;
        }
        std::optional<RosMessage> message = DecodeRos2Message(m.type, data, m.where);
        RequireInput(message.has_value(), m.where,
                     "topic " + m.topic + ": message type " + m.type + " is not one the import "
                     "reads");
        ++stats.delivered;
        return visit(RosBagMessage{m.topic, m.log_time_ns * 1e-9, std::move(*message)});
      } catch (const InputError& e) {
        drop(e.what());
        return true;
      }
    }, &stats.first_drop);
    stats.dropped += storage_dropped;
    return stats;
  }

 private:
  struct RawMessage {
    std::string topic, type, encoding, where;
    int64_t log_time_ns = 0;
    std::string data;
  };

  static std::string TypeOf(const McapReader& reader, const McapChannel& channel) {
    const auto schema = reader.schemas().find(channel.schema_id);
    return NormaliseRosType(schema == reader.schemas().end() ? "" : schema->second.name);
  }

  // Visits the messages of `topics` in every split file, in file order; returns the records
  // the storage readers dropped (salvage), the first one's reason in `first_drop`.
  uint64_t ForEachRaw(const std::vector<std::string>& topics, bool salvage,
                      const std::function<bool(const RawMessage&)>& visit,
                      std::string* first_drop) const {
    auto wanted = [&](const std::string& topic) {
      return std::find(topics.begin(), topics.end(), topic) != topics.end();
    };
    uint64_t dropped = 0;
    for (const std::string& file : layout_.files) {
      const PlainFile plain(file, layout_.file_zstd);
      bool go_on = true;
      std::string drop;
      if (layout_.storage == Ros2Storage::kMcap) {
        McapReader reader(plain.path());
        const McapScanStats stats = reader.Scan(salvage, [&](const McapMessage& m) {
          const McapChannel& channel = reader.channels().at(m.channel_id);
          if (!wanted(channel.topic)) return true;
          return go_on = visit({channel.topic, TypeOf(reader, channel), channel.message_encoding,
                                m.where, static_cast<int64_t>(m.log_time), m.data});
        });
        dropped += stats.dropped_records;
        drop = stats.first_drop;
      } else {
        SqliteBagReader reader(plain.path());
        std::map<int64_t, const SqliteBagReader::Topic*> by_id;
        std::vector<int64_t> ids;
        for (const SqliteBagReader::Topic& t : reader.topics()) {
          if (!wanted(t.name)) continue;
          by_id[t.id] = &t;
          ids.push_back(t.id);
        }
        const bool whole = reader.Read(ids, salvage, [&](const SqliteBagReader::Row& row) {
          const SqliteBagReader::Topic* t = by_id.at(row.topic_id);
          return go_on = visit({t->name, NormaliseRosType(t->type), t->serialization_format,
                                file + ": messages row id " + std::to_string(row.id),
                                row.timestamp_ns, row.data});
        }, &drop);
        if (!whole) ++dropped;
      }
      if (first_drop->empty()) *first_drop = drop;
      if (!go_on) break;
    }
    return dropped;
  }

  std::string path_;
  BagLayout layout_;
};

}  // namespace

const char* ToString(Ros2Storage storage) {
  return storage == Ros2Storage::kMcap ? "mcap" : "sqlite3";
}

std::unique_ptr<RosBagSource> OpenRos2Bag(const std::string& path, Ros2Storage storage) {
  return std::make_unique<Ros2BagSource>(path, storage);
}

}  // namespace millimap
