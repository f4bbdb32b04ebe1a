/* A second DDS vendor for the dds tests: Eclipse Cyclone DDS (C API) with the type support
 * idlc generates from the plugin's own idl/ros2_msgs.idl. UDP on 127.0.0.1 only, no
 * multicast, unicast discovery (Peers 127.0.0.1). One mode per use:
 *
 *   cyclone_peer echo DOMAIN JOINT_TOPIC ARRAY_TOPIC SECONDS
 *     Subscribes to sensor_msgs/JointState on JOINT_TOPIC, prints each sample it takes as
 *       joint_state stamp=SEC.NANOSEC names=A,B position=P0,P1
 *     and, once it has one, publishes std_msgs/Float64MultiArray on ARRAY_TOPIC every
 *     10 ms: data = [position[0] of the newest JointState, position[1], 42 + samples
 *     taken]. Exits 0 once it has sent 100 answers (or after SECONDS with at least one
 *     JointState taken), 1 without any.
 *
 *   cyclone_peer take DOMAIN JOINT_TOPIC COUNT SECONDS volatile|transient_local
 *     A reliable keep-all JointState reader of the given durability; prints "ready" once
 *     it exists, then one joint_state line (as above) per sample. Exits 0 once it has
 *     taken COUNT, 1 after SECONDS with fewer.
 *
 *   cyclone_peer discover DOMAIN JOINT_TOPIC ARRAY_TOPIC SECONDS
 *     A JointState reader and a Float64MultiArray writer (reliable, volatile, keep-last
 *     10, as ROS 2's default profile); prints the CLOCK_MONOTONIC times (s) of
 *       created=T        the participant and both endpoints exist
 *       reader_matched=T its reader matched a writer
 *       writer_matched=T its writer matched a reader
 *     and exits 0 half a second after both matched (so that the other side sees the
 *     matches too), 1 after SECONDS. For measuring discovery.
 *
 * Every mode exits 2 on a usage or DDS error. PEER_TRACE=FILE writes Cyclone's discovery
 * trace to FILE. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "dds/dds.h"
#include "ros2_msgs.h"

#define CONFIG_XML                                                                        \
  "<General><Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>"          \
  "<AllowMulticast>false</AllowMulticast></General>"                                      \
  "<Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>30"       \
  "</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery>"

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static dds_entity_t participant(const char* domain_arg, dds_entity_t* dom) {
  const dds_domainid_t domain = (dds_domainid_t)strtoul(domain_arg, NULL, 10);
  char xml[2048];
  const char* trace = getenv("PEER_TRACE");
  if (trace != NULL && *trace != '\0')
    snprintf(xml, sizeof xml, "%s<Tracing><Category>%s</Category><OutputFile>%s</OutputFile></Tracing>", CONFIG_XML,
             getenv("PEER_TRACE_CATEGORY") ? getenv("PEER_TRACE_CATEGORY") : "discovery", trace);
  else
    snprintf(xml, sizeof xml, "%s", CONFIG_XML);
  *dom = dds_create_domain(domain, xml);
  const dds_entity_t pp = dds_create_participant(domain, NULL, NULL);
  if (*dom < 0 || pp < 0) {
    fprintf(stderr, "cyclone_peer: no participant: %s\n", dds_strretcode(pp < 0 ? pp : *dom));
    exit(2);
  }
  return pp;
}

static void print_joint_state(const sensor_msgs_msg_dds__JointState_* js) {
  printf("joint_state stamp=%d.%09u names=", js->header.stamp.sec, js->header.stamp.nanosec);
  for (uint32_t i = 0; i < js->name._length; ++i) printf("%s%s", i ? "," : "", js->name._buffer[i]);
  printf(" position=");
  for (uint32_t i = 0; i < js->position._length; ++i) printf("%s%.17g", i ? "," : "", js->position._buffer[i]);
  printf("\n");
  fflush(stdout);
}

static int echo(int argc, char** argv) {
  if (argc != 6) {
    fprintf(stderr, "usage: cyclone_peer echo DOMAIN JOINT_TOPIC ARRAY_TOPIC SECONDS\n");
    return 2;
  }
  const double seconds = strtod(argv[5], NULL);
  dds_entity_t dom;
  const dds_entity_t pp = participant(argv[2], &dom);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
  const dds_entity_t jt = dds_create_topic(pp, &sensor_msgs_msg_dds__JointState__desc, argv[3], NULL, NULL);
  const dds_entity_t at = dds_create_topic(pp, &std_msgs_msg_dds__Float64MultiArray__desc, argv[4], NULL, NULL);
  const dds_entity_t rd = dds_create_reader(pp, jt, qos, NULL);
  const dds_entity_t wr = dds_create_writer(pp, at, qos, NULL);
  dds_delete_qos(qos);
  if (jt < 0 || at < 0 || rd < 0 || wr < 0) {
    fprintf(stderr, "cyclone_peer: no topic, reader or writer\n");
    return 2;
  }

  long taken = 0, published = 0;
  double last[2] = {0, 0};
  double out_data[3];
  const double end = now_s() + seconds;
  double next_pub = 0;
  while (now_s() < end) {
    void* samples[1] = {NULL};
    dds_sample_info_t info[1];
    int n;
    while ((n = dds_take(rd, samples, info, 1, 1)) > 0) {
      const sensor_msgs_msg_dds__JointState_* js = samples[0];
      if (info[0].valid_data && js->position._length >= 2) {
        ++taken;
        last[0] = js->position._buffer[0];
        last[1] = js->position._buffer[1];
        print_joint_state(js);
      }
      dds_return_loan(rd, samples, n);
      samples[0] = NULL;
    }
    if (published >= 100) break; /* a second of answers is enough */
    if (taken > 0 && now_s() >= next_pub) {
      std_msgs_msg_dds__Float64MultiArray_ msg;
      memset(&msg, 0, sizeof msg);
      out_data[0] = last[0];
      out_data[1] = last[1];
      out_data[2] = 42.0 + (double)taken;
      msg.data._length = msg.data._maximum = 3;
      msg.data._buffer = out_data;
      msg.data._release = false;
      if (dds_write(wr, &msg) == DDS_RETCODE_OK) ++published;
      next_pub = now_s() + 0.010;
    }
    dds_sleepfor(DDS_MSECS(1));
  }
  dds_delete(pp);
  dds_delete(dom);
  return taken > 0 ? 0 : 1;
}

static int take(int argc, char** argv) {
  if (argc != 7 || (strcmp(argv[6], "volatile") != 0 && strcmp(argv[6], "transient_local") != 0)) {
    fprintf(stderr, "usage: cyclone_peer take DOMAIN JOINT_TOPIC COUNT SECONDS volatile|transient_local\n");
    return 2;
  }
  const long count = strtol(argv[4], NULL, 10);
  const double seconds = strtod(argv[5], NULL);
  dds_entity_t dom;
  const dds_entity_t pp = participant(argv[2], &dom);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  dds_qset_durability(qos, strcmp(argv[6], "volatile") == 0 ? DDS_DURABILITY_VOLATILE : DDS_DURABILITY_TRANSIENT_LOCAL);
  const dds_entity_t jt = dds_create_topic(pp, &sensor_msgs_msg_dds__JointState__desc, argv[3], NULL, NULL);
  const dds_entity_t rd = dds_create_reader(pp, jt, qos, NULL);
  dds_delete_qos(qos);
  if (jt < 0 || rd < 0) {
    fprintf(stderr, "cyclone_peer: no topic or reader\n");
    return 2;
  }
  printf("ready\n");
  fflush(stdout);
  long taken = 0;
  const double end = now_s() + seconds;
  while (taken < count && now_s() < end) {
    void* samples[1] = {NULL};
    dds_sample_info_t info[1];
    int n;
    while ((n = dds_take(rd, samples, info, 1, 1)) > 0) {
      if (info[0].valid_data) {
        ++taken;
        print_joint_state(samples[0]);
      }
      dds_return_loan(rd, samples, n);
      samples[0] = NULL;
    }
    dds_sleepfor(DDS_MSECS(1));
  }
  dds_delete(pp);
  dds_delete(dom);
  return taken >= count ? 0 : 1;
}

static int discover(int argc, char** argv) {
  if (argc != 6) {
    fprintf(stderr, "usage: cyclone_peer discover DOMAIN JOINT_TOPIC ARRAY_TOPIC SECONDS\n");
    return 2;
  }
  const double seconds = strtod(argv[5], NULL);
  dds_entity_t dom;
  const dds_entity_t pp = participant(argv[2], &dom);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
  const dds_entity_t jt = dds_create_topic(pp, &sensor_msgs_msg_dds__JointState__desc, argv[3], NULL, NULL);
  const dds_entity_t at = dds_create_topic(pp, &std_msgs_msg_dds__Float64MultiArray__desc, argv[4], NULL, NULL);
  const dds_entity_t rd = dds_create_reader(pp, jt, qos, NULL);
  const dds_entity_t wr = dds_create_writer(pp, at, qos, NULL);
  dds_delete_qos(qos);
  if (jt < 0 || at < 0 || rd < 0 || wr < 0) {
    fprintf(stderr, "cyclone_peer: no topic, reader or writer\n");
    return 2;
  }
  printf("created=%.6f\n", now_s());
  fflush(stdout);
  int reader_matched = 0, writer_matched = 0;
  const double end = now_s() + seconds;
  while (!(reader_matched && writer_matched) && now_s() < end) {
    dds_subscription_matched_status_t rs;
    dds_publication_matched_status_t ws;
    if (!reader_matched && dds_get_subscription_matched_status(rd, &rs) == DDS_RETCODE_OK && rs.current_count > 0) {
      reader_matched = 1;
      printf("reader_matched=%.6f\n", now_s());
      fflush(stdout);
    }
    if (!writer_matched && dds_get_publication_matched_status(wr, &ws) == DDS_RETCODE_OK && ws.current_count > 0) {
      writer_matched = 1;
      printf("writer_matched=%.6f\n", now_s());
      fflush(stdout);
    }
    dds_sleepfor(DDS_USECS(200));
  }
  if (reader_matched && writer_matched) dds_sleepfor(DDS_MSECS(500));
  dds_delete(pp);
  dds_delete(dom);
  return reader_matched && writer_matched ? 0 : 1;
}

int main(int argc, char** argv) {
  if (argc >= 2 && strcmp(argv[1], "echo") == 0) return echo(argc, argv);
  if (argc >= 2 && strcmp(argv[1], "take") == 0) return take(argc, argv);
  if (argc >= 2 && strcmp(argv[1], "discover") == 0) return discover(argc, argv);
  fprintf(stderr, "usage: cyclone_peer echo|take|discover DOMAIN ...\n");
  return 2;
}
