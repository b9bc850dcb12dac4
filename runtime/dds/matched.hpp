#pragma once
// How many remote endpoints a writer or reader is matched with right now: what a tool or a bench
// waits on before it sends (a fixed sleep would sometimes be one discovery announcement short).
#include <cstdint>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>

namespace gondola::dds {

inline uint32_t matched_readers(eprosima::fastdds::dds::DataWriter* w) {
  eprosima::fastdds::dds::PublicationMatchedStatus s;
  w->get_publication_matched_status(s);
  return static_cast<uint32_t>(s.current_count);
}

inline uint32_t matched_writers(eprosima::fastdds::dds::DataReader* r) {
  eprosima::fastdds::dds::SubscriptionMatchedStatus s;
  r->get_subscription_matched_status(s);
  return static_cast<uint32_t>(s.current_count);
}

}  // namespace gondola::dds
