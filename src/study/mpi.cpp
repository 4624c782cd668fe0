#include "study/mpi.hpp"

#include <chrono>
#include <cstdlib>
#include <fmt/format.h>
#include <mpi.h>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

namespace dermadyn::study {
namespace {

enum Tag : int { request = 1, task = 2, wait = 3, stop = 4 };

void send(const std::string& text, int to, Tag tag) {
  MPI_Send(text.data(), int(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

/// Receives the message that MPI_Probe/Iprobe found.
std::string receive(const MPI_Status& status) {
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  std::string text(std::size_t(count), '\0');
  MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return text;
}

nlohmann::json to_json(const Task& t) {
  return {{"configuration", t.spec.configuration},
          {"mass_g", t.spec.mass_g},
          {"velocity_m_s", t.spec.velocity_m_s},
          {"id", t.id},
          {"case_yaml", t.case_yaml}};
}

Task task_from(const nlohmann::json& j) {
  return {{j.at("configuration").get<int>(), j.at("mass_g").get<double>(),
           j.at("velocity_m_s").get<double>()},
          j.at("id").get<std::string>(),
          j.at("case_yaml").get<std::string>()};
}

} // namespace

bool launched_by_mpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr ||
         std::getenv("PMIX_RANK") != nullptr;
}

MpiSession::MpiSession() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error("MPI: the library does not allow threads beside MPI calls");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  MPI_Finalize();
}

void MpiSession::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort(); // MPI_Abort does not return
}

void serve_ranks(Coordinator& coordinator, const MpiSession& mpi) {
  // Each rank's case in flight, by rank.
  std::vector<std::optional<Task>> running(std::size_t(mpi.size()));
  int active = mpi.size() - 1;
  while (active > 0) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, Tag::request, MPI_COMM_WORLD, &flag, &status);
    if (!flag) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5)); // no busy wait
      continue;
    }
    const int rank = status.MPI_SOURCE;
    const nlohmann::json message = nlohmann::json::parse(receive(status));
    std::optional<Task>& slot = running[std::size_t(rank)];
    if (message.contains("result") && slot) {
      coordinator.complete(*slot, result_from_json(message["result"]), fmt::format("rank{}", rank));
      slot.reset();
    }
    if (std::optional<Task> t = coordinator.take()) {
      slot = std::move(t);
      send(to_json(*slot).dump(), rank, Tag::task);
    } else if (coordinator.finished()) {
      send("{}", rank, Tag::stop);
      --active;
    } else {
      send("{}", rank, Tag::wait);
    }
  }
}

void work_for_rank0(const std::filesystem::path& out, const MpiSession& mpi) {
  if (mpi.rank() == 0) {
    throw std::logic_error("work_for_rank0: rank 0 coordinates; only ranks above it work");
  }
  nlohmann::json message = nlohmann::json::object();
  while (true) {
    send(message.dump(), 0, Tag::request);
    MPI_Status status;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    const std::string text = receive(status);
    if (status.MPI_TAG == Tag::stop) {
      return;
    }
    message = nlohmann::json::object();
    if (status.MPI_TAG == Tag::wait) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      continue;
    }
    const Task t = task_from(nlohmann::json::parse(text));
    message["result"] = result_json(run_task(out, t));
  }
}

} // namespace dermadyn::study
