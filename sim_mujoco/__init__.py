"""Physics world in MuJoCo: scenes, the world API, rendering and ball calibration."""
