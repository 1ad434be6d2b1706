# Installs the python package llama_system_tests (catkin_python_setup in CMakeLists.txt).
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["llama_system_tests"], package_dir={"": "python"}))
