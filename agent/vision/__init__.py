"""The robot's vision: section 2 of the seed report on YUYV camera frames.

``process(image, camera)`` runs the whole pipeline on one frame and returns a
``FrameResult`` (ball, posts, lines, corners with their candidate concrete corners, robots);
``Vision`` adds the U/V swap check at start. Frames come from a camera (``agent.platform``:
the synthetic camera, or V4L2 on a Nao); ``agent.vision.render`` draws them from a scene.
"""

from agent.vision.process import FrameResult, Vision, process

__all__ = ["FrameResult", "Vision", "process"]
