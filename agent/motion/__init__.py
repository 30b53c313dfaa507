"""The Nao's motion: kinematics (``kinematics``, ``cameras``), the ZMP preview-control walk
(``walk``), keyframe motions (``keyframes``) and the engine that runs them every platform
cycle (``engine``)."""
