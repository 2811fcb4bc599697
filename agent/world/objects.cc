#include "agent/world/objects.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "agent/util/strings.h"
#include "agent/world/csv_reader.h"

namespace gda::world {
namespace {

const std::set<std::string> kSplits = {"test", "train1", "train2", "train3"};

}  // namespace

std::vector<int> FeatureContext::RowsOf(int oidx) const {
  std::vector<int> rows;
  for (size_t r = 0; r < row_oidx.size(); ++r)
    if (row_oidx[r] == oidx) rows.push_back(static_cast<int>(r));
  return rows;
}

Result<FeatureContext> LoadFeatureContext(const std::string& path, const std::vector<Object>& objects) {
  FeatureContext ctx;
  std::string stem = std::filesystem::path(path).stem().string();
  size_t dash = stem.find('-');
  if (dash == std::string::npos) return Status::InvalidArgument(path + ": file name must be <behavior>-<modality>.csv");
  ctx.name = stem;
  ctx.behavior = stem.substr(0, dash);
  ctx.modality = stem.substr(dash + 1);
  std::set<std::pair<int, int>> seen;
  std::map<int, int> trials_per_object;
  std::vector<std::string> header;
  std::vector<float> values;  // row-major, read straight from the file's fields
  Status read = ForEachCsvRow(path, {"oidx", "trial"}, &header,
                              [&](int line, const std::vector<std::string_view>& fields) -> Status {
    if (ctx.dim == 0) {
      ctx.dim = static_cast<int>(header.size()) - 2;
      if (ctx.dim <= 0) return Status::AtLine(path, 1, "no feature columns");
    }
    auto oidx = ParseInt(fields[0]);
    auto trial = ParseInt(fields[1]);
    if (!oidx || !trial) return Status::AtLine(path, line, "oidx and trial must be integers");
    bool known = std::any_of(objects.begin(), objects.end(), [&](const Object& o) { return o.oidx == *oidx; });
    if (!known) return Status::AtLine(path, line, "unknown object " + std::string(fields[0]));
    if (!seen.insert({*oidx, *trial}).second)
      return Status::AtLine(path, line, "duplicate trial " + std::string(fields[1]) + " of object " +
                                            std::string(fields[0]));
    for (int d = 0; d < ctx.dim; ++d) {
      auto v = ParseDouble(fields[d + 2]);
      if (!v) return Status::AtLine(path, line, "column " + header[d + 2] + " is not a finite number: '" +
                                                    std::string(fields[d + 2]) + "'");
      values.push_back(static_cast<float>(*v));
    }
    ctx.row_oidx.push_back(*oidx);
    ctx.row_trial.push_back(*trial);
    ++trials_per_object[*oidx];
    return Status::Ok();
  });
  if (!read.ok()) return read;
  if (ctx.dim == 0) {  // a header and no rows
    ctx.dim = static_cast<int>(header.size()) - 2;
    if (ctx.dim <= 0) return Status::AtLine(path, 1, "no feature columns");
  }
  ctx.features = Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      values.data(), static_cast<Eigen::Index>(ctx.row_oidx.size()), ctx.dim);
  for (const Object& o : objects) {
    if (!trials_per_object.count(o.oidx)) return Status::Corruption(path + ": object " + std::to_string(o.oidx) + " has no trials");
    if (trials_per_object[o.oidx] != trials_per_object.begin()->second)
      return Status::Corruption(path + ": object " + std::to_string(o.oidx) + " has " +
                                std::to_string(trials_per_object[o.oidx]) + " trials, others have " +
                                std::to_string(trials_per_object.begin()->second));
  }
  return ctx;
}

Result<ObjectSet> ObjectSet::Load(const std::string& dir) {
  namespace fs = std::filesystem;
  ObjectSet set;
  set.dir_ = dir;
  auto table = ReadCsv(dir + "/objects.csv", {"oidx", "name", "split", "image"});
  if (!table.ok()) return table.status();
  for (const CsvRow& row : table->rows) {
    auto oidx = ParseInt(row.fields[0]);
    if (!oidx || *oidx < 0) return Status::AtLine(table->path, row.line, "oidx must be a non-negative integer");
    if (set.Find(*oidx)) return Status::AtLine(table->path, row.line, "duplicate object " + row.fields[0]);
    if (!kSplits.count(row.fields[2]))
      return Status::AtLine(table->path, row.line, "split must be test, train1, train2 or train3, not '" + row.fields[2] + "'");
    if (!fs::exists(dir + "/" + row.fields[3]))
      return Status::AtLine(table->path, row.line, "image '" + row.fields[3] + "' does not exist");
    set.objects_.push_back({*oidx, row.fields[1], row.fields[2], row.fields[3]});
  }
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir + "/features", ec))
    if (entry.path().extension() == ".csv") files.push_back(entry.path());
  if (ec) return Status::IoError(dir + "/features: " + ec.message());
  if (files.empty()) return Status::Corruption(dir + "/features: no feature files");
  // The robot explored every object with each behaviour and modality: a world
  // missing one would silently ground with 16 contexts instead of 17.
  for (const char* behavior : {"drop", "grasp", "hold", "lift", "lower", "press", "push"})
    for (const char* modality : {"audio", "haptics"})
      if (!fs::exists(dir + "/features/" + behavior + "-" + modality + ".csv"))
        return Status::NotFound(dir + "/features/" + behavior + "-" + modality + ".csv: feature file missing");
  for (const char* modality : {"color", "fpfh", "fc7"})
    if (!fs::exists(dir + "/features/look-" + std::string(modality) + ".csv"))
      return Status::NotFound(dir + "/features/look-" + std::string(modality) + ".csv: feature file missing");
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    auto ctx = LoadFeatureContext(file.string(), set.objects_);
    if (!ctx.ok()) return ctx.status();
    set.contexts_.push_back(std::move(*ctx));
  }
  return set;
}

const Object* ObjectSet::Find(int oidx) const {
  for (const Object& o : objects_)
    if (o.oidx == oidx) return &o;
  return nullptr;
}

std::vector<int> ObjectSet::InSplit(const std::string& split) const {
  std::vector<int> out;
  for (const Object& o : objects_)
    if (o.split == split) out.push_back(o.oidx);
  return out;
}

}  // namespace gda::world
