"""A recorded pcap's messages as registered ids, so the window says them in the operator's
language while the CLI keeps the English sentence, word for word as before they had ids."""

from __future__ import annotations

from core.reasons import register

M_PCAP_MISSING = register("pcap_missing", "pcap file {path} does not exist")
M_PCAP_UNREADABLE = register("pcap_unreadable", "{path} is not a readable pcap file: {detail}")
M_PCAP_NO_PACKETS = register("pcap_no_packets", "pcap file {path} holds no Velodyne data packets")
M_PCAP_CANNOT_READ = register("pcap_cannot_read", "cannot read {path}: {detail}")
M_PCAP_TOO_SHORT = register("pcap_too_short", "{path} is not a pcap file (too short)")
M_PCAP_NOT_ETHERNET = register(
    "pcap_not_ethernet", "{path} is not a little-endian Ethernet pcap file"
)
M_PCAP_CUT = register("pcap_cut", "{path} ends inside a packet (cut short while written?)")
