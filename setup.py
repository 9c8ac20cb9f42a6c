# catkin_python_setup: the Python helpers of src/humanoid_skills (not to be run by hand).
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["humanoid_skills"], package_dir={"": "src"}))
