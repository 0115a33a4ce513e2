from setuptools import find_packages, setup

package_name = 'szn_util'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='SZN-MPC maintainers',
    maintainer_email='maintainers@szn-mpc.dev',
    description='What every szn node shares: the entry point, parameter declaration with '
                'live changes, the interface contract (topics, types, QoS) and stamps.',
    license='Apache-2.0',
    extras_require={'test': ['pytest']},
)
