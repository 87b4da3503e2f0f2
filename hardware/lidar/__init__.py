"""Velodyne LiDARs: live UDP receiver, pcap replay, packet decoding (velodyne-decoder) and the
VLP-16 packet encoder the test harness uses."""
