#pragma once

#include <llama_msgs/StrideReport.h>

#include <memory>
#include <string>
#include <vector>

#include "llama_world/ros/conversions.h"
#include "stride_model/collector.h"
#include "stride_model/stride_sample.h"

namespace rosbag {
class Bag;
}

namespace stride_model {

/// Topic the simulator publishes strides on, and the one the writer records them under.
constexpr const char* kStrideTopic = "/llama/stride";
/// std_msgs/String written once by StrideBagWriter: where the strides came from.
constexpr const char* kDataSourceTopic = "/stride_model/data_source";

/// What a bag holds for training.
struct StrideBagContents {
  std::vector<StrideRecord> samples;  //!< every llama_msgs/StrideReport, any topic, in bag time order
  std::vector<std::string> sources;   //!< kDataSourceTopic values (empty for e.g. `rosbag record` bags)
};

/// Appends the strides and data-source labels of @p file to @p out. An unreadable, truncated or
/// corrupt bag gives an error naming the file and the problem; @p out is unchanged then.
Status readStrideBag(const std::string& file, StrideBagContents* out);

/// Writes strides to a bag so that an interrupted writer never leaves a bag that looks
/// complete: everything goes to FILE.partial, and only close() renames it to FILE. The
/// destructor of an unclosed writer closes FILE.partial and leaves it as it is.
class StrideBagWriter {
 public:
  /// Creates FILE.partial (overwriting an old one) and records @p source on kDataSourceTopic.
  static Status open(const std::string& file, const std::string& source, std::unique_ptr<StrideBagWriter>* out);
  ~StrideBagWriter();
  StrideBagWriter(const StrideBagWriter&) = delete;
  StrideBagWriter& operator=(const StrideBagWriter&) = delete;

  Status write(const StrideRecord& sample);
  /// Closes the bag (writing its index) and renames FILE.partial to FILE.
  Status close();
  const std::string& file() const { return file_; }

 private:
  StrideBagWriter(std::string file, std::unique_ptr<rosbag::Bag> bag);
  std::string file_;
  std::unique_ptr<rosbag::Bag> bag_;
  bool closed_ = false;
  ros::Time last_time_ = ros::TIME_MIN;  //!< bag time of the last message
};

/// RunStore keeping one bag per run, DIR/run_NNNN.bag, so that an interrupted collection keeps
/// every finished run and a new collection into the same DIR resumes where it stopped.
class BagRunStore : public RunStore {
 public:
  explicit BagRunStore(std::string dir) : dir_(std::move(dir)) {}
  bool hasRun(const RunSpec& run) const override;
  Status openRun(const RunSpec& run, const std::string& source, std::unique_ptr<RunWriter>* writer) override;
  std::string runFile(const RunSpec& run) const;

 private:
  std::string dir_;
};

/// Concatenates the strides of @p inputs (in order) into @p output via StrideBagWriter.
/// @p source labels the merged bag.
Status mergeStrideBags(const std::vector<std::string>& inputs, const std::string& output, const std::string& source,
                       std::size_t* strides);

}  // namespace stride_model
