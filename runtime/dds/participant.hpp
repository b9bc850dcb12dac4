#pragma once
// One DDS participant per process, its QoS from the deployment's profile file, and the topics,
// writers and readers the bridge and the tools create on it. Non-real-time code only.
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "runtime/dds/domain.hpp"
#include "runtime/dds/glue.hpp"

namespace eprosima::fastdds::dds {
class DomainParticipant;
class DomainParticipantListener;
class DataReaderListener;
class DataWriterListener;
class Publisher;
class Subscriber;
class Topic;
}  // namespace eprosima::fastdds::dds

namespace gondola::dds {

// Loads a QoS profile file once per process. Throws std::runtime_error naming the file when it is
// missing, unreadable, or rejected by Fast DDS (which would otherwise only log and carry on with
// defaults). Empty path: nothing to load, built-in defaults apply.
void load_qos_profiles(const std::string& path);

// A ground tool's lease: the flight processes' own (deploy/qos.xml's leaseDuration). With the
// default 20 s, an outage between their lease and 20 s (a link down, a stopped process) left the
// tool dropped by nobody while it had dropped the process: Fast DDS 2.9.1 then never matched the
// two again, and the tool saw nothing of that process until it restarted (docs/platform-notes.md).
// Equal leases make both sides of a lost link drop and rediscover each other.
inline constexpr double kGroundToolLeaseS = 5.0;

class Participant {
 public:
  // `listener` (optional, outliving the participant) hears discovery from the first announcement on.
  // With domain.security on, it authenticates as that identity (runtime/dds/security.hpp).
  // `joins_late`: a ground tool's participant, which meets every process at once when it starts;
  // with security it then hears discovery on one socket only (why: participant.cpp).
  // `lease_s` > 0: the others drop this participant (and match no more of its endpoints) that long
  // after they last heard of it, instead of the profile's lease.
  Participant(const Domain& domain, const std::string& name, const std::string& qos_file,
              fdds::DomainParticipantListener* listener = nullptr, bool joins_late = false, double lease_s = 0);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  // The same topic name always maps to one topic (and one type). `reliable` comes from the role
  // of the endpoint (a command, an acknowledgement, an event: reliable; sampled state: best
  // effort), never from the type.
  fdds::DataWriter* writer(const std::string& topic, const TypeGlue& glue, bool reliable);
  // `late_joiner`: also receive what reliable writers (TRANSIENT_LOCAL, deploy/qos.xml) still hold
  // from before this reader matched them; a commander needs it for the acknowledgement, which the
  // component may write before its side of the match is complete.
  fdds::DataReader* reader(const std::string& topic, const TypeGlue& glue, bool reliable, bool late_joiner = false);
  // The same for a type known only at run time (a dynamic type built from its TypeObject).
  // `history_depth` > 0 overrides the profile's (a ground tool reading a 13 kHz topic in bursts).
  fdds::DataWriter* writer(const std::string& topic, fdds::TypeSupport type, bool reliable);
  fdds::DataReader* reader(const std::string& topic, fdds::TypeSupport type, bool reliable, int history_depth = 0);
  // Every sample, in order, however far behind a reader falls (KEEP_ALL: the writer waits rather
  // than drop; VOLATILE); the listener hears matches: the lockstep link's endpoints
  // (runtime/dds/lockstep.hpp).
  fdds::DataWriter* ordered_writer(const std::string& topic, const TypeGlue& glue, fdds::DataWriterListener* listener);
  fdds::DataReader* ordered_reader(const std::string& topic, const TypeGlue& glue, fdds::DataReaderListener* listener);
  fdds::DomainParticipant* raw() const { return participant_; }
  int domain() const { return domain_; }
  bool secure() const { return security_.on(); }

 private:
  fdds::Topic* topic(const std::string& name, const std::string& type_name,
                     const std::function<fdds::TypeSupport()>& type_support);
  fdds::DataWriter* writer_on(fdds::Topic* topic, bool reliable);
  fdds::DataReader* reader_on(fdds::Topic* topic, bool reliable, int history_depth = 0, bool late_joiner = false);

  // Why an endpoint could not be made: with security, most likely its permissions.
  std::string refused(const std::string& what, const std::string& topic) const;

  int domain_;
  Security security_;
  bool profiles_ = false;
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, fdds::Topic*> topics_;
};

}  // namespace gondola::dds
