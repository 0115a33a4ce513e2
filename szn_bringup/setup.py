from glob import glob

from setuptools import find_packages, setup

package_name = 'szn_bringup'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        # ROS 2 launch files of the onboard graph (ros2 launch szn_bringup FILE)
        ('share/' + package_name + '/launch', glob('launch/*.launch.yaml')),
        # the scenes of `szn launch` (their own format: szn_bringup/scenes/README.md)
        ('share/' + package_name + '/scenes', glob('scenes/*.yaml')),
        ('share/' + package_name + '/bags', glob('bags/*.mcap')),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='SZN-MPC maintainers',
    maintainer_email='maintainers@szn-mpc.dev',
    description='Bringup: scenes, onboard launch files, shipped bags and the onboard '
                'one-process runner.',
    license='Apache-2.0',
    extras_require={'test': ['pytest']},
    entry_points={
        'console_scripts': [
            'onboard_process = szn_bringup.entry:onboard_process',
        ],
    },
)
