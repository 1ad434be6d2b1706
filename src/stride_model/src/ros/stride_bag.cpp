#include "stride_model/ros/stride_bag.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <std_msgs/String.h>

#include <sys/stat.h>
#include <cstdio>
#include <mutex>
#include <set>

namespace stride_model {

namespace {

ros::Time bagTime(double stamp) {
  ros::Time t;
  if (stamp > ros::TIME_MIN.toSec())
    t.fromSec(stamp);
  else
    t = ros::TIME_MIN;
  return t;
}

/// rosbag::Bag creates and destroys its encryptor plugin through a class loader that is not
/// thread-safe; collect opens one bag per worker thread, so opening, closing and destroying
/// bags is serialised (writing to different bags is not).
std::mutex& bagLifecycleMutex() {
  static std::mutex m;
  return m;
}

bool fileExists(const std::string& f) {
  struct stat st;
  return ::stat(f.c_str(), &st) == 0;
}

/// Closes @p bag (under the lifecycle mutex, held by the caller) and returns close()'s error, empty on
/// success. After a failed write (a full disk) rosbag::Bag's close() throws again, and so would its
/// destructor, which terminates the program: a bag that cannot close is leaked instead.
std::string closeOrLeak(std::unique_ptr<rosbag::Bag>* bag) {
  std::string error;
  try {
    (*bag)->close();
  } catch (const std::exception& e) {
    error = e.what();
    (void)bag->release();
  }
  bag->reset();
  return error;
}

}  // namespace

Status readStrideBag(const std::string& file, StrideBagContents* out) {
  if (!fileExists(file)) return Status::failure("cannot read bag " + file + ": no such file");
  StrideBagContents read;
  try {
    std::lock_guard<std::mutex> lock(bagLifecycleMutex());  // reading is not parallel anyway
    rosbag::Bag bag;
    bag.open(file, rosbag::bagmode::Read);
    const std::string stride_type = ros::message_traits::DataType<llama_msgs::StrideReport>::value();
    const std::string string_type = ros::message_traits::DataType<std_msgs::String>::value();
    rosbag::View view(bag);
    for (const rosbag::MessageInstance& m : view) {
      if (m.getDataType() == stride_type) {
        const auto msg = m.instantiate<llama_msgs::StrideReport>();
        if (!msg)
          return Status::failure("bag " + file + ": a StrideReport on " + m.getTopic() +
                                 " does not match the message definition");
        read.samples.push_back(llama_world::fromMsg(*msg));
      } else if (m.getTopic() == kDataSourceTopic && m.getDataType() == string_type) {
        const auto msg = m.instantiate<std_msgs::String>();
        if (msg) read.sources.push_back(msg->data);
      }
    }
    bag.close();
  } catch (const std::exception& e) {
    // rosbag reports truncated files as BagUnindexedException/BagFormatException/BagIOException,
    // and bad chunks as ros::serialization errors.
    return Status::failure("cannot read bag " + file + " (truncated or corrupt?): " + e.what());
  }
  out->samples.insert(out->samples.end(), read.samples.begin(), read.samples.end());
  out->sources.insert(out->sources.end(), read.sources.begin(), read.sources.end());
  return Status::success();
}

StrideBagWriter::StrideBagWriter(std::string file, std::unique_ptr<rosbag::Bag> bag)
    : file_(std::move(file)), bag_(std::move(bag)) {}

StrideBagWriter::~StrideBagWriter() {
  std::lock_guard<std::mutex> lock(bagLifecycleMutex());
  // A close that fails while unwinding has no one to tell; the .partial file is left for inspection.
  if (bag_) closeOrLeak(&bag_);
}

Status StrideBagWriter::open(const std::string& file, const std::string& source,
                             std::unique_ptr<StrideBagWriter>* out) {
  // The bag is renamed over FILE at close(): only over a regular file or nothing (not a device).
  struct stat st;
  if (::stat(file.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    return Status::failure("cannot write bag " + file + ": it exists and is not a regular file");
  std::lock_guard<std::mutex> lock(bagLifecycleMutex());
  auto bag = std::make_unique<rosbag::Bag>();
  try {
    bag->open(file + ".partial", rosbag::bagmode::Write);
    std_msgs::String label;
    label.data = source;
    bag->write(kDataSourceTopic, ros::TIME_MIN, label);
  } catch (const std::exception& e) {
    closeOrLeak(&bag);
    return Status::failure("cannot write bag " + file + ".partial: " + e.what());
  }
  out->reset(new StrideBagWriter(file, std::move(bag)));
  return Status::success();
}

Status StrideBagWriter::write(const StrideRecord& sample) {
  if (closed_) return Status::failure("bag " + file_ + " is closed");
  try {
    // Bag time must not go backwards, or a merged bag (whose runs each start at sim time ~0)
    // would read back interleaved; header.stamp keeps the sim time.
    ros::Time t = bagTime(sample.endTime());
    if (t <= last_time_) t = last_time_ + ros::Duration(0, 1000);
    bag_->write(kStrideTopic, t, llama_world::toMsg(sample));
    last_time_ = t;
  } catch (const std::exception& e) {
    return Status::failure("cannot write to bag " + file_ + ".partial: " + e.what());
  }
  return Status::success();
}

Status StrideBagWriter::close() {
  if (closed_) return Status::success();
  std::string error;
  {
    std::lock_guard<std::mutex> lock(bagLifecycleMutex());
    error = closeOrLeak(&bag_);
  }
  closed_ = true;
  if (!error.empty()) return Status::failure("cannot close bag " + file_ + ".partial: " + error);
  const std::string partial = file_ + ".partial";
  if (std::rename(partial.c_str(), file_.c_str()) != 0)
    return Status::failure("cannot rename " + partial + " to " + file_);
  return Status::success();
}

namespace {

class BagRunWriter : public RunWriter {
 public:
  explicit BagRunWriter(std::unique_ptr<StrideBagWriter> bag) : bag_(std::move(bag)) {}
  Status write(const StrideRecord& sample) override { return bag_->write(sample); }
  Status commit() override { return bag_->close(); }

 private:
  std::unique_ptr<StrideBagWriter> bag_;
};

}  // namespace

std::string BagRunStore::runFile(const RunSpec& run) const {
  char name[32];
  std::snprintf(name, sizeof name, "run_%04d.bag", run.id);
  return dir_ + "/" + name;
}

bool BagRunStore::hasRun(const RunSpec& run) const { return fileExists(runFile(run)); }

Status BagRunStore::openRun(const RunSpec& run, const std::string& source, std::unique_ptr<RunWriter>* writer) {
  std::unique_ptr<StrideBagWriter> bag;
  const Status s = StrideBagWriter::open(runFile(run), source, &bag);
  if (!s.ok()) return s;
  *writer = std::make_unique<BagRunWriter>(std::move(bag));
  return Status::success();
}

Status mergeStrideBags(const std::vector<std::string>& inputs, const std::string& output, const std::string& source,
                       std::size_t* strides) {
  std::unique_ptr<StrideBagWriter> writer;
  Status s = StrideBagWriter::open(output, source, &writer);
  if (!s.ok()) return s;
  std::size_t count = 0;
  for (const std::string& in : inputs) {
    StrideBagContents contents;
    s = readStrideBag(in, &contents);
    if (!s.ok()) return s;
    for (const std::string& label : contents.sources)
      if (label != source)
        return Status::failure(in + " holds strides from '" + label + "', not '" + source +
                               "'; remove it to record the run again");
    for (const StrideRecord& sample : contents.samples) {
      s = writer->write(sample);
      if (!s.ok()) return s;
    }
    count += contents.samples.size();
  }
  s = writer->close();
  if (!s.ok()) return s;
  if (strides) *strides = count;
  return Status::success();
}

}  // namespace stride_model
