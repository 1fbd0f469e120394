"""ParaView side of TestPVReader: opens image stacks with the "Image stack (OpenImageIO)"
reader proxy (paraview.simple.ImagestackOpenImageIO) and writes what it read.

    pv-run pvbatch pv_reader.py CONFIG.json

Config: {"readers": [{"properties": {...reader proxy properties...}, "output": PREFIX}]}.
Writes PREFIX.vti (the data, fetched to the client) and PREFIX.json (its data information
as ParaView reports it).
"""
import json
import sys

from paraview import simple as S
from paraview import servermanager as sm
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter


def read(entry):
    reader = S.ImagestackOpenImageIO(**entry["properties"])
    reader.UpdatePipeline()
    info = reader.GetDataInformation()
    array = reader.PointData.values()[0] if len(reader.PointData) else None
    record = {
        "xml_name": reader.GetXMLName(),
        "points": info.GetNumberOfPoints(),
        "extent": list(info.GetExtent()),
        "bounds": list(info.GetBounds()),
        "array": array.GetName() if array else None,
        "range": list(array.GetRange(0)) if array else None,
    }
    w = vtkXMLImageDataWriter()
    w.SetFileName(entry["output"] + ".vti")
    w.SetInputData(sm.Fetch(reader))
    record["written"] = w.Write()
    with open(entry["output"] + ".json", "w") as f:
        json.dump(record, f, indent=1)


if __name__ == "__main__":
    with open(sys.argv[1]) as f:
        for entry in json.load(f)["readers"]:
            read(entry)
