/* A participant of another vendor's DDS (Eclipse Cyclone DDS) on a gondola domain, for the
 * interoperability test. Built from the same IDL with Cyclone's own compiler (idlc).
 *
 *   cyclone_peer read DOMAIN SECONDS TOPIC=TYPE...
 *       creates a best-effort reader on each topic (matches reliable and best-effort writers)
 *       and prints, per topic, "topic NAME created|refused samples N last_seq S".
 *   cyclone_peer command DOMAIN MODE TIMEOUT_S
 *       sends a ModeCommand (mode 0 stop, ...) on cmd/modes/command and waits for its
 *       CommandAck on modes/ack: prints "ack command_id I accepted A reason R", exit 0;
 *       exit 1 if none came within the timeout. */
#include <dds/dds.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "gondola_all.h"

/* cyclone_types.c, generated: every message type of idl/ by its DDS name. */
struct type_entry {
  const char* name;
  const dds_topic_descriptor_t* descriptor;
};
extern const struct type_entry cyclone_types[];

static const dds_topic_descriptor_t* find_type(const char* name) {
  for (const struct type_entry* t = cyclone_types; t->name; ++t)
    if (strcmp(t->name, name) == 0) return t->descriptor;
  return NULL;
}

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

enum { kMaxTopics = 128, kBatch = 64 };

static int read_topics(dds_entity_t participant, double seconds, int n, char** specs) {
  if (n > kMaxTopics) {
    fprintf(stderr, "cyclone_peer: at most %d topics\n", kMaxTopics);
    return 2;
  }
  dds_entity_t readers[kMaxTopics];
  long samples[kMaxTopics];
  unsigned long long last_seq[kMaxTopics];
  char* names[kMaxTopics];
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, kBatch);
  for (int i = 0; i < n; ++i) {
    char* eq = strchr(specs[i], '=');
    if (!eq) {
      fprintf(stderr, "cyclone_peer: expected TOPIC=TYPE, got '%s'\n", specs[i]);
      return 2;
    }
    *eq = '\0';
    names[i] = specs[i];
    samples[i] = 0;
    last_seq[i] = 0;
    readers[i] = -1;
    const dds_topic_descriptor_t* type = find_type(eq + 1);
    if (!type) {
      printf("topic %s refused unknown_type %s\n", names[i], eq + 1);
      continue;
    }
    const dds_entity_t topic = dds_create_topic(participant, type, names[i], NULL, NULL);
    if (topic < 0) {
      printf("topic %s refused %s\n", names[i], dds_strretcode(topic));
      continue;
    }
    readers[i] = dds_create_reader(participant, topic, qos, NULL);
    if (readers[i] < 0) printf("topic %s refused reader %s\n", names[i], dds_strretcode(readers[i]));
  }
  dds_delete_qos(qos);
  const double end = now_s() + seconds;
  void* loans[kBatch];
  dds_sample_info_t infos[kBatch];
  while (now_s() < end) {
    for (int i = 0; i < n; ++i) {
      if (readers[i] < 0) continue;
      loans[0] = NULL;
      const dds_return_t got = dds_take(readers[i], loans, infos, kBatch, kBatch);
      for (int k = 0; k < got; ++k) {
        if (!infos[k].valid_data) continue;
        ++samples[i];
        /* Every gondola message starts with its SampleHeader. */
        last_seq[i] = ((const gondola_msg_SampleHeader*)loans[k])->seq;
      }
      if (got > 0) dds_return_loan(readers[i], loans, got);
    }
    dds_sleepfor(DDS_MSECS(5));
  }
  for (int i = 0; i < n; ++i)
    if (readers[i] >= 0) printf("topic %s created samples %ld last_seq %llu\n", names[i], samples[i], last_seq[i]);
  return 0;
}

static int wait_matched(dds_entity_t writer, double timeout_s) {
  const double end = now_s() + timeout_s;
  dds_publication_matched_status_t st;
  while (now_s() < end) {
    if (dds_get_publication_matched_status(writer, &st) == DDS_RETCODE_OK && st.current_count > 0) return 1;
    dds_sleepfor(DDS_MSECS(20));
  }
  return 0;
}

static int send_mode(dds_entity_t participant, int mode, double timeout_s) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  const dds_entity_t cmd_topic = dds_create_topic(participant, &gondola_msg_ModeCommand_desc, "cmd/modes/command", NULL, NULL);
  const dds_entity_t ack_topic = dds_create_topic(participant, &gondola_msg_CommandAck_desc, "modes/ack", NULL, NULL);
  if (cmd_topic < 0 || ack_topic < 0) {
    fprintf(stderr, "cyclone_peer: cannot create the command topics: %s\n",
            dds_strretcode(cmd_topic < 0 ? cmd_topic : ack_topic));
    return 2;
  }
  const dds_entity_t reader = dds_create_reader(participant, ack_topic, qos, NULL);
  const dds_entity_t writer = dds_create_writer(participant, cmd_topic, qos, NULL);
  dds_delete_qos(qos);
  if (!wait_matched(writer, timeout_s)) {
    fprintf(stderr, "cyclone_peer: no reader of cmd/modes/command within %.0f s\n", timeout_s);
    return 1;
  }
  gondola_msg_ModeCommand cmd;
  memset(&cmd, 0, sizeof cmd);
  srand((unsigned)time(NULL) ^ (unsigned)getpid());
  cmd.command_id = 0x43000000u | ((unsigned)rand() & 0xffffffu);
  cmd.mode = (uint8_t)mode;
  cmd.header.stamp_ns = (long long)(now_s() * 1e9);
  const double end = now_s() + timeout_s;
  double next_send = 0;
  while (now_s() < end) {
    /* The reader side may match a little after the writer side: send again until answered. */
    if (now_s() >= next_send) {
      cmd.header.seq += 1;
      dds_write(writer, &cmd);
      next_send = now_s() + 1.0;
    }
    void* loans[8] = {NULL};
    dds_sample_info_t infos[8];
    const dds_return_t got = dds_take(reader, loans, infos, 8, 8);
    for (int k = 0; k < got; ++k) {
      const gondola_msg_CommandAck* ack = loans[k];
      if (!infos[k].valid_data || ack->command_id != cmd.command_id) continue;
      printf("ack command_id %u accepted %d reason %s\n", ack->command_id, ack->accepted ? 1 : 0, ack->reason);
      dds_return_loan(reader, loans, got);
      return 0;
    }
    if (got > 0) dds_return_loan(reader, loans, got);
    dds_sleepfor(DDS_MSECS(10));
  }
  fprintf(stderr, "cyclone_peer: no acknowledgement of command %u within %.0f s\n", cmd.command_id, timeout_s);
  return 1;
}

int main(int argc, char** argv) {
  if (argc < 4) {
    fprintf(stderr,
            "usage: cyclone_peer read DOMAIN SECONDS TOPIC=TYPE...\n"
            "       cyclone_peer command DOMAIN MODE TIMEOUT_S\n");
    return 2;
  }
  const dds_entity_t participant = dds_create_participant((dds_domainid_t)atoi(argv[2]), NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "cyclone_peer: dds_create_participant: %s\n", dds_strretcode(participant));
    return 2;
  }
  int rc = 2;
  if (strcmp(argv[1], "read") == 0) {
    rc = read_topics(participant, atof(argv[3]), argc - 4, argv + 4);
  } else if (strcmp(argv[1], "command") == 0 && argc == 5) {
    rc = send_mode(participant, atoi(argv[3]), atof(argv[4]));
  } else {
    fprintf(stderr, "cyclone_peer: unknown use '%s'\n", argv[1]);
  }
  dds_delete(participant);
  return rc;
}
