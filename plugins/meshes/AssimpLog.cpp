#include "meshes/AssimpLog.h"

#include "model/base/JsonText.h"

#include <assimp/DefaultLogger.hpp>
#include <assimp/Logger.hpp>

namespace mien::meshes
{

struct AssimpLog::Messages
{
  std::mutex mutex; // Assimp may log from its own threads
  std::vector<std::string> kept;
  size_t more = 0;
};

namespace
{

constexpr size_t keptAtMost = 20;

std::mutex& importTurn()
{
  static std::mutex turn;
  return turn;
}

class GatheringLogger final : public Assimp::Logger
{
public:
  explicit GatheringLogger(std::shared_ptr<AssimpLog::Messages> messages)
    : Assimp::Logger(Assimp::Logger::NORMAL)
    , messages_(std::move(messages))
  {
  }
  bool attachStream(Assimp::LogStream*, unsigned int) override { return false; }
  bool detachStream(Assimp::LogStream*, unsigned int) override { return false; }

private:
  void OnDebug(const char*) override {}
  void OnVerboseDebug(const char*) override {}
  void OnInfo(const char*) override {}
  void OnWarn(const char* message) override { keep(message); }
  void OnError(const char* message) override { keep(message); }

  void keep(const char* message)
  {
    std::string text = model::asUtf8(message != nullptr ? message : ""); // a file's bytes may be in it
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' '))
    {
      text.pop_back();
    }
    const std::lock_guard lock(messages_->mutex);
    if (messages_->kept.size() < keptAtMost)
    {
      messages_->kept.push_back(text.substr(0, 400));
    }
    else
    {
      ++messages_->more;
    }
  }

  std::shared_ptr<AssimpLog::Messages> messages_;
};

} // namespace

AssimpLog::AssimpLog()
  : turn_(importTurn())
  , messages_(std::make_shared<Messages>())
{
  Assimp::DefaultLogger::set(new GatheringLogger(messages_)); // owned by Assimp until kill()
}

AssimpLog::~AssimpLog()
{
  Assimp::DefaultLogger::kill(); // deletes our logger, back to Assimp's silent NullLogger
}

std::vector<std::string> AssimpLog::warnings(const std::string& name) const
{
  const std::lock_guard lock(messages_->mutex);
  std::vector<std::string> out;
  for (const std::string& message : messages_->kept)
  {
    out.push_back(name + ": Assimp: " + message);
  }
  if (messages_->more > 0)
  {
    out.push_back(name + ": Assimp: " + std::to_string(messages_->more) + " more messages");
  }
  return out;
}

} // namespace mien::meshes
