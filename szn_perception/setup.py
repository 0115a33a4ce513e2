from glob import glob

from setuptools import find_packages, setup

package_name = 'szn_perception'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        ('share/' + package_name + '/config', glob('config/*.yaml')),
        # ROS 2 launch files (ros2 launch PKG FILE; the scenes of szn launch include them)
        ('share/' + package_name + '/launch', glob('launch/*.launch.yaml')),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='SZN-MPC maintainers',
    maintainer_email='maintainers@szn-mpc.dev',
    description='Pedestrian tracking from mocap detections, snapshots once per walking step.',
    license='Apache-2.0',
    extras_require={'test': ['pytest']},
    entry_points={
        'console_scripts': [
            'pedestrian_tracker = szn_perception.entry:pedestrian_tracker',
        ],
    },
)
