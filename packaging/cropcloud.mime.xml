<?xml version="1.0" encoding="UTF-8"?>
<!-- MIME types cropcloud opens. Debian 12's shared-mime-info knows none of the point-cloud formats (it maps *.pcd
     to Photo CD images only), so LAS, LAZ, PCD and PLY are declared here too, each with its file signature so a
     Photo CD image is not taken for a PCL file. application/vnd.las and application/vnd.laszip are the types
     registered with IANA by ASPRS. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-cropcloud-project">
    <sub-class-of type="application/json"/>
    <comment>cropcloud project</comment>
    <generic-icon name="text-x-generic"/>
    <glob pattern="*.cropcloud"/>
  </mime-type>
  <mime-type type="application/vnd.las">
    <comment>LAS point cloud</comment>
    <acronym>LAS</acronym>
    <expanded-acronym>LASer file format</expanded-acronym>
    <magic priority="50"><match type="string" offset="0" value="LASF"/></magic>
    <glob pattern="*.las"/>
  </mime-type>
  <mime-type type="application/vnd.laszip">
    <comment>LAZ compressed point cloud</comment>
    <acronym>LAZ</acronym>
    <glob pattern="*.laz"/>
  </mime-type>
  <mime-type type="application/x-pcl-pcd">
    <comment>PCL point cloud</comment>
    <acronym>PCD</acronym>
    <expanded-acronym>Point Cloud Data</expanded-acronym>
    <magic priority="60">
      <match type="string" offset="0" value="# .PCD"/>
      <match type="string" offset="0" value="VERSION"/>
    </magic>
    <glob pattern="*.pcd" weight="40"/>
  </mime-type>
  <mime-type type="model/x-ply">
    <comment>PLY point cloud or mesh</comment>
    <acronym>PLY</acronym>
    <expanded-acronym>Polygon File Format</expanded-acronym>
    <magic priority="50"><match type="string" offset="0" value="ply&#10;"/></magic>
    <glob pattern="*.ply"/>
  </mime-type>
</mime-info>
