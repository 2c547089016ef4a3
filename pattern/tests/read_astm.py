"""Reads DXF-ASTM files with ezdxf (a second reader beside the dxf crate) and prints, as a JSON list with
one entry per file, what tests/dxf_astm_ezdxf.rs checks: the audit's errors, and for every block its layers, piece
text, notch points and the area (mm^2) and closedness of its boundary and sew line."""

import json
import sys

from ezdxf import recover


def polylines(block, layer):
    found = []
    for line in block.query("POLYLINE"):
        if line.dxf.layer == layer:
            points = [tuple(v.dxf.location)[:2] for v in line.vertices]
            area = 0.0
            for (x0, y0), (x1, y1) in zip(points, points[1:] + points[:1]):
                area += x0 * y1 - x1 * y0
            found.append({"closed": line.is_closed, "area_mm2": abs(area) / 2, "vertices": len(points)})
    return found


def read(path):
    doc, auditor = recover.readfile(path)
    blocks = {}
    for block in doc.blocks:
        if block.name.startswith("*"):
            continue
        blocks[block.name] = {
            "layers": sorted({e.dxf.layer for e in block}),
            "piece_text": [t.dxf.text for t in block.query("TEXT") if t.dxf.layer == "1"],
            "notches": sum(1 for p in block.query("POINT") if p.dxf.layer == "4"),
            "boundary": polylines(block, "1"),
            "sew": polylines(block, "14"),
        }
    inserts = [e.dxf.name for e in doc.modelspace() if e.dxftype() == "INSERT"]
    style = [e.dxf.text for e in doc.modelspace() if e.dxftype() == "TEXT"]
    return {
        "version": doc.dxfversion,
        "audit_errors": len(auditor.errors),
        "blocks": blocks,
        "inserts": inserts,
        "style_text": style,
    }


if __name__ == "__main__":
    print(json.dumps([read(path) for path in sys.argv[1:]]))
