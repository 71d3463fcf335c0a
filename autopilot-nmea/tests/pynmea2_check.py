#!/usr/bin/env python3
"""Parses every sentence our writers emit with pynmea2 (an independent NMEA 0183 client).

Usage: pynmea2_check.py FILE   (one sentence per line, as written by the emit_sentences example)

Every line must pass pynmea2's framing regex and checksum (pynmea2.parse(check=True)). For the
formatters pynmea2 knows (RMC GGA GNS VTG HDT ROT VHW VBW RSA RPM ZDA WPL RTE TXT) the sentence
must parse into its class, and a few fields are cross-checked against the raw text. pynmea2 1.19
has no class for ROR PRC TRC HTD ALF ALC ACN ARC THS: for those it raises SentenceTypeError, which it does only
after the framing and checksum have been accepted; the script then checks the field count
against the layout we document (D-NMEA-04). Exit status 0 only if every line passes.
"""
import sys
from collections import Counter

import pynmea2

# Data fields per formatter, as our writers emit them (layout edition in D-NMEA-04).
FIELD_COUNT = {"ROR": 5, "PRC": 8, "TRC": 8, "HTD": 17, "ALF": 13, "ACN": 6, "ARC": 5, "THS": 2}


def check(line):
    if line.startswith("$PXAPS,"):
        # Our proprietary status (D-NMEA-12): pynmea2 frames it as a proprietary sentence of
        # manufacturer XAP (checksum checked) without knowing its fields.
        msg = pynmea2.parse(line, check=True)
        if not isinstance(msg, pynmea2.ProprietarySentence) or msg.manufacturer != "XAP":
            raise ValueError("not read as an XAP proprietary sentence")
        if len(line[1:line.index("*")].split(",")) - 1 != 10:
            raise ValueError("PXAPS: not 10 fields")
        return "PXAPS (proprietary, framing+checksum by pynmea2, layout by field count)"
    try:
        msg = pynmea2.parse(line, check=True)
    except pynmea2.SentenceTypeError:
        formatter = line[3:6]
        body = line[1:line.index("*")]
        fields = body.split(",")[1:]
        if formatter == "ALC":
            want = 4 + 4 * int(fields[3])
        else:
            want = FIELD_COUNT.get(formatter)
        if want is None:
            raise ValueError(f"pynmea2 does not know {formatter} and no layout to check")
        if len(fields) != want:
            raise ValueError(f"{formatter}: {len(fields)} fields, layout has {want}")
        return formatter + " (framing+checksum by pynmea2, layout by field count)"
    kind = msg.sentence_type
    if kind in ("RMC", "GGA", "GNS"):
        lat = float(msg.latitude)
        lon = float(msg.longitude)
        if not (-90 <= lat <= 90 and -180 <= lon <= 180):
            raise ValueError(f"position out of range {lat} {lon}")
    if kind == "RMC" and msg.status != "A":
        raise ValueError("RMC status not A")
    if kind == "HDT" and not (0 <= float(msg.heading) < 360):
        raise ValueError("HDT heading out of [0, 360)")
    if kind == "VTG" and float(msg.spd_over_grnd_kts) < 0:
        raise ValueError("VTG negative speed")
    if kind == "ROT" and msg.status != "A":
        raise ValueError("ROT status")
    if kind == "ZDA" and not (msg.year >= 2026 and 1 <= msg.month <= 12 and 1 <= msg.day <= 31):
        raise ValueError(f"ZDA date {msg.year}-{msg.month}-{msg.day}")
    if kind == "WPL":
        # pynmea2's WPL has the raw ddmm.mmmmm fields (no latitude/longitude properties).
        lat = (int(msg.lat[:2]) + float(msg.lat[2:]) / 60) * (1 if msg.lat_dir == "N" else -1)
        lon = (int(msg.lon[:3]) + float(msg.lon[3:]) / 60) * (1 if msg.lon_dir == "E" else -1)
        if msg.lat_dir not in "NS" or msg.lon_dir not in "EW":
            raise ValueError("WPL hemisphere")
        if not (-90 <= lat <= 90 and -180 <= lon <= 180) or not msg.waypoint_id:
            raise ValueError(f"WPL {lat} {lon} {msg.waypoint_id!r}")
    if kind == "RTE":
        if not (1 <= int(msg.sen_num) <= int(msg.num_in_seq)) or msg.start_type not in "cw":
            raise ValueError("RTE header")
        if not msg.waypoint_list or any(not w for w in msg.waypoint_list):
            raise ValueError(f"RTE waypoints {msg.waypoint_list!r}")
    if kind == "TXT" and not msg.text.startswith("ROUTE "):
        raise ValueError(f"TXT text {msg.text!r}")
    return kind + " (parsed by pynmea2)"


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    counts = Counter()
    failures = 0
    with open(sys.argv[1], encoding="ascii") as f:
        for number, raw in enumerate(f, 1):
            line = raw.rstrip("\r\n")
            if not line:
                continue
            try:
                counts[check(line)] += 1
            except Exception as e:  # noqa: BLE001 - every failure is reported with its line
                failures += 1
                print(f"line {number}: {line!r}: {type(e).__name__}: {e}")
    for kind, n in sorted(counts.items()):
        print(f"{n:6d}  {kind}")
    total = sum(counts.values())
    print(f"pynmea2 {pynmea2.version if hasattr(pynmea2, 'version') else ''}: {total} sentences ok, {failures} failed")
    return 1 if failures or total == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
