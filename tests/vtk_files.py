"""A small reader of the ParaView files ljcz writes (.pvd, .pvtu, .vtu), to check them.

Reads ASCII arrays and base64 binary arrays, zlib-compressed (vtkZLibDataCompressor with
UInt32 headers, as deal.II writes them) or not. Python 3 standard library only.
"""

import base64
import math
import os
import struct
import xml.etree.ElementTree as ElementTree
import zlib

TYPES = {"Float32": "f", "Float64": "d", "Int32": "i", "Int64": "q", "UInt8": "B",
         "UInt32": "I", "UInt64": "Q"}


def read_pvd(path):
    """[(time, file)] of a .pvd collection, in file order."""
    root = ElementTree.parse(path).getroot()
    return [(float(data.get("timestep")), data.get("file"))
            for data in root.find("Collection").findall("DataSet")]


def pvtu_pieces(path):
    """The .vtu pieces a .pvtu record names, as paths."""
    root = ElementTree.parse(path).getroot()
    directory = os.path.dirname(path)
    return [os.path.join(directory, piece.get("Source"))
            for piece in root.find("PUnstructuredGrid").findall("Piece")]


def _decode_binary(text, code, compressed):
    text = "".join(text.split())
    if not compressed:
        # One base64 block: a UInt32 byte count, then the values.
        raw = base64.b64decode(text)
        size = struct.unpack("<I", raw[:4])[0]
        return raw[4:4 + size]
    # The header (number of blocks, block size, last block size, compressed sizes) is
    # encoded on its own; its length follows from the number of blocks.
    n_blocks = struct.unpack("<I", base64.b64decode(text[:8])[:4])[0]
    header_length = 4 * math.ceil((3 + n_blocks) * 4 / 3)
    header = struct.unpack("<%dI" % (3 + n_blocks), base64.b64decode(text[:header_length]))
    data = base64.b64decode(text[header_length:])
    raw, offset = b"", 0
    for size in header[3:]:
        raw += zlib.decompress(data[offset:offset + size])
        offset += size
    return raw


def read_data_array(element, compressed):
    """The values of one DataArray as a list of numbers."""
    code = TYPES[element.get("type")]
    if element.get("format") == "ascii":
        convert = float if code in "fd" else int
        return [convert(value) for value in element.text.split()]
    raw = _decode_binary(element.text, code, compressed)
    return list(struct.unpack("<%d%s" % (len(raw) // struct.calcsize(code), code), raw))


class Vtu:
    """One .vtu piece: numbers of points and cells, and its arrays by section and name
    (the points under ("Points", "Points"))."""

    def __init__(self, path):
        root = ElementTree.parse(path).getroot()
        compressed = root.get("compressor") == "vtkZLibDataCompressor"
        if compressed and root.get("header_type", "UInt32") != "UInt32":
            raise ValueError("%s: only UInt32 headers are read" % path)
        piece = root.find("UnstructuredGrid").find("Piece")
        self.n_points = int(piece.get("NumberOfPoints"))
        self.n_cells = int(piece.get("NumberOfCells"))
        self.arrays = {}
        self.components = {}
        for section in ("Points", "Cells", "PointData", "CellData"):
            part = piece.find(section)
            if part is None:
                continue
            for element in part.findall("DataArray"):
                name = element.get("Name") or section
                self.arrays[(section, name)] = read_data_array(element, compressed)
                self.components[(section, name)] = int(element.get("NumberOfComponents", "1"))

    def consistent(self):
        """Does every array hold as many values as its points or cells need?"""
        for (section, name), values in self.arrays.items():
            per = self.components[(section, name)]
            if section in ("Points", "PointData") and len(values) != per * self.n_points:
                return False
            if section == "CellData" and len(values) != per * self.n_cells:
                return False
        offsets = self.arrays.get(("Cells", "offsets"), [])
        connectivity = self.arrays.get(("Cells", "connectivity"), [])
        return (len(offsets) == self.n_cells and (not offsets or offsets[-1] == len(connectivity))
                and all(0 <= i < self.n_points for i in connectivity))

    def finite(self):
        return all(math.isfinite(value) for values in self.arrays.values() for value in values)


def read_frame(pvtu_path):
    """The pieces of one frame, read."""
    return [Vtu(piece) for piece in pvtu_pieces(pvtu_path)]


def series_bytes(directory):
    """Bytes of every .vtu piece in a directory."""
    return sum(os.path.getsize(os.path.join(directory, name))
               for name in os.listdir(directory) if name.endswith(".vtu"))
