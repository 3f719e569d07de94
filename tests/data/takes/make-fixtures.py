#!/usr/bin/env python3
# Writes the take fixtures in this folder. They are ours: synthetic values written to the headers
# the formats document (docs/vocabularies.md), not any tool's output (OpenFace's output is for
# non-commercial use only). Run it from this folder; the files are committed.
import json, math

ARKIT = ["eyeBlinkLeft", "eyeLookDownLeft", "eyeLookInLeft", "eyeLookOutLeft", "eyeLookUpLeft", "eyeSquintLeft",
         "eyeWideLeft", "eyeBlinkRight", "eyeLookDownRight", "eyeLookInRight", "eyeLookOutRight", "eyeLookUpRight",
         "eyeSquintRight", "eyeWideRight", "jawForward", "jawRight", "jawLeft", "jawOpen", "mouthClose",
         "mouthFunnel", "mouthPucker", "mouthRight", "mouthLeft", "mouthSmileLeft", "mouthSmileRight",
         "mouthFrownLeft", "mouthFrownRight", "mouthDimpleLeft", "mouthDimpleRight", "mouthStretchLeft",
         "mouthStretchRight", "mouthRollLower", "mouthRollUpper", "mouthShrugLower", "mouthShrugUpper",
         "mouthPressLeft", "mouthPressRight", "mouthLowerDownLeft", "mouthLowerDownRight", "mouthUpperUpLeft",
         "mouthUpperUpRight", "browDownLeft", "browDownRight", "browInnerUp", "browOuterUpLeft", "browOuterUpRight",
         "cheekPuff", "cheekSquintLeft", "cheekSquintRight", "noseSneerLeft", "noseSneerRight", "tongueOut"]
ANGLES = ["HeadYaw", "HeadPitch", "HeadRoll", "LeftEyeYaw", "LeftEyePitch", "LeftEyeRoll", "RightEyeYaw",
          "RightEyePitch", "RightEyeRoll"]

def pascal(name):
    return name[0].upper() + name[1:]

def smile(f, frames):
    # A smile that rises and falls, a blink in the middle, the jaw a little open.
    s = math.sin(math.pi * f / (frames - 1))
    values = {n: 0.0 for n in ARKIT}
    values["mouthSmileLeft"] = values["mouthSmileRight"] = round(0.9 * s, 4)
    values["cheekSquintLeft"] = values["cheekSquintRight"] = round(0.5 * s, 4)
    values["jawOpen"] = round(0.2 * s, 4)
    blink = max(0.0, 1 - abs(f - frames // 2) / 3)
    values["eyeBlinkLeft"] = values["eyeBlinkRight"] = round(blink, 4)
    return values

# Live Link Face, as the app writes it: 30 fps, the trailing comma, BlendShapeCount 61.
frames = 45
with open("livelink-smile.csv", "w") as out:
    out.write(",".join(["Timecode", "BlendShapeCount"] + [pascal(n) for n in ARKIT] + ANGLES) + ",\n")
    for f in range(frames):
        tc = "10:23:%02d:%02d.368" % (11 + f // 30, f % 30)
        v = smile(f, frames)
        angles = [round(0.1 * math.sin(f / 10), 5), 0.0, 0.0] + [0.0] * 6
        out.write(",".join([tc, "61"] + ["%g" % v[n] for n in ARKIT] + ["%g" % a for a in angles]) + ",\n")

# A variant seen in the wild: lower-case names, "BlendshapeCount", another order, a 30 fps take
# written with a 60 fps timecode (the frame field steps by 2), no trailing comma.
with open("livelink-variant.csv", "w") as out:
    names = list(reversed(ARKIT))
    out.write(",".join(["timecode", "blendshapecount"] + [n.lower() for n in names] + [a.lower() for a in ANGLES]) + "\n")
    for f in range(frames):
        frame60 = 2 * f
        tc = "00:00:%02d:%02d.000" % (frame60 // 60, frame60 % 60)
        v = smile(f, frames)
        out.write(",".join([tc, "61"] + ["%g" % v[n] for n in names] + ["0"] * len(ANGLES)) + "\n")

# OpenFace 2.x FeatureExtraction's documented columns (landmarks and shape parameters left out),
# every name after a space as some builds write them; frame 10 lost (success 0), frame 11 unsure.
AUS_R = [1, 2, 4, 5, 6, 7, 9, 10, 12, 14, 15, 17, 20, 23, 25, 26, 45]
AUS_C = [1, 2, 4, 5, 6, 7, 9, 10, 12, 14, 15, 17, 20, 23, 25, 26, 28, 45]
with open("openface-smile.csv", "w") as out:
    header = ["frame", "face_id", "timestamp", "confidence", "success", "gaze_0_x", "gaze_0_y", "gaze_0_z",
              "gaze_1_x", "gaze_1_y", "gaze_1_z", "gaze_angle_x", "gaze_angle_y", "pose_Tx", "pose_Ty", "pose_Tz",
              "pose_Rx", "pose_Ry", "pose_Rz"] + ["AU%02d_r" % a for a in AUS_R] + ["AU%02d_c" % a for a in AUS_C]
    out.write(", ".join(header) + "\n")
    for f in range(30):
        s = math.sin(math.pi * f / 29)
        ok = 0 if f == 10 else 1
        conf = 0.4 if f == 11 else 0.98
        r = {a: 0.0 for a in AUS_R}
        r[6] = round(2.5 * s, 3)
        r[12] = round(4.0 * s, 3)
        if f == 10 or f == 11:
            r[12] = 0.0  # a tracking glitch, to be held over
        row = [f + 1, 0, "%.3f" % (f / 30), conf, ok, 0, 0, -1, 0, 0, -1, round(0.1 * s, 4), 0.0, 0, 0, 600,
               0.05, 0.0, 0.0] + [r[a] for a in AUS_R] + [1 if r.get(a, 0) > 1 else 0 for a in AUS_C]
        out.write(", ".join(str(x) for x in row) + "\n")

# Rhubarb Lip Sync, a short sentence: "Bob, make my map." (cues by hand, in Rhubarb's shapes).
cues = [(0.00, "X"), (0.20, "A"), (0.30, "D"), (0.45, "A"), (0.55, "X"), (0.65, "A"), (0.75, "C"), (0.90, "B"),
        (1.00, "A"), (1.10, "D"), (1.25, "C"), (1.35, "A"), (1.45, "D"), (1.60, "A"), (1.70, "X")]
with open("rhubarb-sentence.tsv", "w") as out:
    for t, shape in cues:
        out.write("%.2f\t%s\n" % (t, shape))
with open("rhubarb-sentence.json", "w") as out:
    json.dump({"metadata": {"soundFile": "sentence.wav", "duration": 1.80},
               "mouthCues": [{"start": t, "end": (cues[i + 1][0] if i + 1 < len(cues) else 1.80), "value": shape}
                             for i, (t, shape) in enumerate(cues)]}, out, indent=2)
    out.write("\n")

# The same sentence as a Moho switch file at 24 fps (frames from 1), in Preston Blair's names.
blair = {"X": "rest", "A": "MBP", "B": "etc", "C": "E", "D": "AI"}
with open("moho-sentence.dat", "w") as out:
    out.write("MohoSwitch1\n")
    for t, shape in cues:
        out.write("%d %s\n" % (round(t * 24) + 1, blair[shape]))

# py-feat's CSV (a Fex from detect_video): a face box, AU01 ... AU43 in 0-1, the head angles and
# emotions, "frame" counting video frames; frames 4 and 5 found no face (their cells are nan).
PYFEAT_AUS = [1, 2, 4, 5, 6, 7, 9, 10, 11, 12, 14, 15, 17, 20, 23, 24, 25, 26, 28, 43]
with open("pyfeat-smile.csv", "w") as out:
    out.write(",".join(["frame", "FaceRectX", "FaceRectY", "FaceRectWidth", "FaceRectHeight", "FaceScore"] +
                       ["AU%02d" % a for a in PYFEAT_AUS] + ["Pitch", "Roll", "Yaw", "anger", "happiness"]) + "\n")
    for f in range(12):
        s = math.sin(math.pi * f / 11)
        aus = {a: 0.0 for a in PYFEAT_AUS}
        aus[6], aus[12] = round(0.6 * s, 3), round(0.9 * s, 3)
        lost = f in (4, 5)
        cells = ["nan"] * len(PYFEAT_AUS) if lost else [str(aus[a]) for a in PYFEAT_AUS]
        out.write(",".join([str(f), "100", "80", "200", "240", "0.99"] + cells + ["2.0", "0.0", "-3.0", "0.01", str(round(s, 3))]) + "\n")

# The same sentence as Rhubarb's XML.
with open("rhubarb-sentence.xml", "w") as out:
    out.write('<?xml version="1.0" encoding="utf-8"?>\n<rhubarbResult>\n  <metadata>\n'
              '    <soundFile>sentence.wav</soundFile>\n    <duration>1.80</duration>\n  </metadata>\n  <mouthCues>\n')
    for i, (t, shape) in enumerate(cues):
        end = cues[i + 1][0] if i + 1 < len(cues) else 1.80
        out.write('    <mouthCue start="%.2f" end="%.2f">%s</mouthCue>\n' % (t, end, shape))
    out.write("  </mouthCues>\n</rhubarbResult>\n")

# The same sentence as a Papagayo document (.pgo) at 24 fps, frames from 0: one voice, one
# phrase, each word's phonemes in Preston Blair's shapes (m-ey-k: MBP E etc; m-ay: MBP AI E).
words = [("Bob,", 5, 12, [(5, "MBP"), (7, "O"), (11, "MBP")]),
         ("make", 16, 23, [(16, "MBP"), (18, "E"), (22, "etc")]),
         ("my", 24, 31, [(24, "MBP"), (26, "AI"), (30, "E")]),
         ("map.", 32, 40, [(32, "MBP"), (35, "AI"), (38, "MBP")])]
with open("papagayo-sentence.pgo", "w") as out:
    out.write("lipsync version 1\nsentence.wav\n24\n44\n1\n\tVoice 1\n\tBob, make my map.\n\t1\n")
    out.write("\t\tBob, make my map.\n\t\t5\n\t\t40\n\t\t%d\n" % len(words))
    for text, first, last, phonemes in words:
        out.write("\t\t\t%s %d %d %d\n" % (text, first, last, len(phonemes)))
        for frame, shape in phonemes:
            out.write("\t\t\t\t%d %s\n" % (frame, shape))
