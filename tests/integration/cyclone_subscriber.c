/* A Cyclone DDS subscriber built by idlc from gpmppi's own IDL: the proof that another DDS stack
 * reads our topics. It takes one PointCloud and one Twist, prints their values, and exits 0.
 * The type names are those ROS 2 puts on the wire (gpmppi_msgs::msg::dds_::PointCloud_), as
 * rmw_cyclonedds does: idlc names the type after the IDL module, so the descriptor is copied
 * with the ROS 2 name. */
#include <dds/dds.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "geometry_msgs/msg/Twist.h"
#include "gpmppi_msgs/msg/PointCloud.h"

static dds_entity_t make_reader(dds_entity_t participant, const dds_topic_descriptor_t* desc,
                                const char* ros_type, const char* topic_name) {
  /* The descriptor's members are const: copy its bytes, then set the name through a cast. */
  dds_topic_descriptor_t* renamed = malloc(sizeof *renamed);
  memcpy(renamed, desc, sizeof *renamed);
  *(const char**)&renamed->m_typename = ros_type;
  dds_entity_t topic = dds_create_topic(participant, renamed, topic_name, NULL, NULL);
  if (topic < 0) {
    fprintf(stderr, "create_topic %s: %s\n", topic_name, dds_strretcode(-topic));
    exit(2);
  }
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  dds_entity_t reader = dds_create_reader(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (reader < 0) {
    fprintf(stderr, "create_reader %s: %s\n", topic_name, dds_strretcode(-reader));
    exit(2);
  }
  return reader;
}

int main(int argc, char** argv) {
  const int domain = argc > 1 ? atoi(argv[1]) : 0;
  dds_entity_t participant = dds_create_participant((dds_domainid_t)domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "create_participant: %s\n", dds_strretcode(-participant));
    return 2;
  }
  dds_entity_t points = make_reader(participant, &gpmppi_msgs_msg_PointCloud_desc,
                                    "gpmppi_msgs::msg::dds_::PointCloud_", "rt/gpmppi/points");
  dds_entity_t cmd = make_reader(participant, &geometry_msgs_msg_Twist_desc,
                                 "geometry_msgs::msg::dds_::Twist_", "rt/cmd_vel");
  printf("ready\n");
  fflush(stdout);

  int got_cloud = 0, got_twist = 0;
  for (int i = 0; i < 3000 && !(got_cloud && got_twist); ++i) {
    void* samples[1] = {NULL};
    dds_sample_info_t info[1];
    if (!got_cloud && dds_take(points, samples, info, 1, 1) > 0 && info[0].valid_data) {
      const gpmppi_msgs_msg_PointCloud* c = samples[0];
      printf("cloud seq=%u count=%u stamp=%d.%u pose=%g,%g,%g,%g", c->seq, c->count, c->stamp.sec,
             c->stamp.nanosec, c->sensor_pose.x, c->sensor_pose.y, c->sensor_pose.z,
             c->sensor_pose.qw);
      for (unsigned k = 0; k < 3; ++k) {
        printf(" p%u=%g,%g,%g,%g", k, c->points[k].x, c->points[k].y, c->points[k].z,
               c->points[k].intensity);
      }
      printf(" last=%g\n", c->points[c->count - 1].x);
      got_cloud = 1;
      dds_return_loan(points, samples, 1);
    } else if (samples[0] != NULL) {
      dds_return_loan(points, samples, 1);
    }
    samples[0] = NULL;
    if (!got_twist && dds_take(cmd, samples, info, 1, 1) > 0 && info[0].valid_data) {
      const geometry_msgs_msg_Twist* t = samples[0];
      printf("twist linear=%g,%g,%g angular=%g,%g,%g\n", t->linear.x, t->linear.y, t->linear.z,
             t->angular.x, t->angular.y, t->angular.z);
      got_twist = 1;
      dds_return_loan(cmd, samples, 1);
    } else if (samples[0] != NULL) {
      dds_return_loan(cmd, samples, 1);
    }
    fflush(stdout);
    dds_sleepfor(DDS_MSECS(10));
  }
  dds_delete(participant);
  return got_cloud && got_twist ? 0 : 1;
}
