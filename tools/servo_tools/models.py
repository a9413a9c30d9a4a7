"""The FMUs the exporter writes, by modelIdentifier, in the exporter's order.

The Rust side is the source (`servo_fmu::fmus::MODELS`, exported by build-fmu, one committed
modelDescription/<modelIdentifier>.xml each); tests/python/test_tooling.py checks this list
against the archives build-fmu reports and against modelDescription/.
"""

MODELS = ("HydraulicServo", "TvblfController", "ServoLoop", "PaperExample")
