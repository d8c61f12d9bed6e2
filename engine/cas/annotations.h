#pragma once

// The built-in annotation types of the common analysis structure. Their names are the ones the
// knowledge base and the query language use. Frames: "_C" is the camera frame, "_W" the world.

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "engine/cas/annotation.h"
#include "engine/cas/hypothesis.h"

namespace sherlock {

/// Semantic colour: the share of each colour word among the hypothesis's pixels.
struct SemanticColor final : AnnotationOf<SemanticColor> {
  static constexpr std::string_view kTypeName = "SemanticColor";
  std::string color;                     // the dominant word
  std::map<std::string, double> shares;  // word -> share in [0, 1], summing to 1
  FieldList Fields() const override { return {{"color", color}, {"shares", shares}}; }
};

/// A normalised colour histogram for matching (bins over hue, saturation and value).
struct ColorHistogram final : AnnotationOf<ColorHistogram> {
  static constexpr std::string_view kTypeName = "ColorHistogram";
  std::vector<double> bins;  // sums to 1
  FieldList Fields() const override { return {{"bins", bins}}; }
};

/// Semantic shape: box, round or flat (the paper's domain); refinements such as cylinder are
/// kinds of these in the knowledge base.
struct Shape final : AnnotationOf<Shape> {
  static constexpr std::string_view kTypeName = "Shape";
  std::string shape;
  std::map<std::string, double> scores;  // shape word -> fit score in [0, 1]
  FieldList Fields() const override { return {{"shape", shape}, {"scores", scores}}; }
};

/// 3D geometry: oriented bounding box in the camera frame, and in the world frame when known.
struct Geometry final : AnnotationOf<Geometry> {
  static constexpr std::string_view kTypeName = "Geometry";
  Eigen::Vector3d center_C = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation_C = Eigen::Quaterniond::Identity();
  Eigen::Vector3d extent_m = Eigen::Vector3d::Zero();  // full box size along its own axes
  double volume_m3 = 0.0;
  double height_above_support_m = 0.0;
  FieldList Fields() const override {
    return {{"center", std::vector<double>{center_C.x(), center_C.y(), center_C.z()}},
            {"orientation", std::vector<double>{orientation_C.x(), orientation_C.y(),
                                                orientation_C.z(), orientation_C.w()}},
            {"extent", std::vector<double>{extent_m.x(), extent_m.y(), extent_m.z()}},
            {"volume", volume_m3},
            {"height", height_above_support_m}};
  }
};

/// Semantic size class: small, medium or big (thresholds documented by the annotator).
struct SemanticSize final : AnnotationOf<SemanticSize> {
  static constexpr std::string_view kTypeName = "SemanticSize";
  std::string size;
  // size word -> share in [0, 1], summing to 1: one word, or more when the measurement allows
  // them (a hidden top makes the height a lower bound: the word and the next bigger one)
  std::map<std::string, double> scores;
  FieldList Fields() const override { return {{"size", size}, {"scores", scores}}; }
};

/// 6-DoF pose of the object: in the camera frame, and in the world frame when the camera pose is
/// known.
struct Pose final : AnnotationOf<Pose> {
  static constexpr std::string_view kTypeName = "Pose";
  Eigen::Isometry3d X_CO = Eigen::Isometry3d::Identity();
  bool has_world = false;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  FieldList Fields() const override;
};

/// A class label from a classifier or recogniser.
struct Classification final : AnnotationOf<Classification> {
  static constexpr std::string_view kTypeName = "Classification";
  std::string class_name;
  FieldList Fields() const override { return {{"class", class_name}}; }
};

/// Where the object is relative to the semantic map: the region it is on or in.
struct Location final : AnnotationOf<Location> {
  static constexpr std::string_view kTypeName = "Location";
  std::string region;    // e.g. "counter_top"
  std::string category;  // e.g. "table-top"
  std::string relation;  // "on" or "in"
  FieldList Fields() const override {
    return {{"region", region}, {"category", category}, {"relation", relation}};
  }
};

/// A named detection by a task-specific expert (a handle, an opening, a transparent object).
struct Detection final : AnnotationOf<Detection> {
  static constexpr std::string_view kTypeName = "Detection";
  std::string name;
  FieldList Fields() const override { return {{"name", name}}; }
};

/// A parametric model fitted to the hypothesis's points by an expert (SacModelFitter):
/// "cylinder" (axis_C through center_C, radius, height along the axis) or "sphere" (center_C,
/// radius). volume_m3 is the model's enclosed volume (pi r^2 h, 4/3 pi r^3); for a container
/// open at the top the knowledge base reads it as the capacity.
struct ModelFit final : AnnotationOf<ModelFit> {
  static constexpr std::string_view kTypeName = "ModelFit";
  std::string model;
  Eigen::Vector3d center_C = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_C = Eigen::Vector3d::UnitZ();  // unit, pointing up for a cylinder
  double radius_m = 0.0;
  double height_m = 0.0;  // cylinders: extent of the points along the axis
  double volume_m3 = 0.0;
  double inlier_ratio = 0.0;  // share of the hypothesis's points within the fit's tolerance
  FieldList Fields() const override {
    return {{"model", model},
            {"center", std::vector<double>{center_C.x(), center_C.y(), center_C.z()}},
            {"axis", std::vector<double>{axis_C.x(), axis_C.y(), axis_C.z()}},
            {"radius", radius_m},
            {"height", height_m},
            {"volume", volume_m3},
            {"inlier_ratio", inlier_ratio}};
  }
};

/// The opening of a container: a circle at its top (centre, normal pointing out of the
/// container, radius), from a circle fit to the rim points.
struct Opening final : AnnotationOf<Opening> {
  static constexpr std::string_view kTypeName = "Opening";
  Eigen::Vector3d center_C = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_C = Eigen::Vector3d::UnitZ();
  double radius_m = 0.0;
  FieldList Fields() const override {
    return {{"center", std::vector<double>{center_C.x(), center_C.y(), center_C.z()}},
            {"normal", std::vector<double>{normal_C.x(), normal_C.y(), normal_C.z()}},
            {"radius", radius_m}};
  }
};

/// Where a gripper can take the object, camera frame: contact points in pairs (a two-finger
/// grasp closes from points[2k] towards points[2k+1]) or single points with an approach
/// direction, and what they are on ("handle", "faces").
struct GraspPoints final : AnnotationOf<GraspPoints> {
  static constexpr std::string_view kTypeName = "GraspPoints";
  std::string on;
  std::vector<Eigen::Vector3d> points_C;
  std::vector<Eigen::Vector3d> approach_C;  // unit, one per point
  FieldList Fields() const override {
    std::vector<double> flat, approach;
    for (const auto& p : points_C) flat.insert(flat.end(), {p.x(), p.y(), p.z()});
    for (const auto& a : approach_C) approach.insert(approach.end(), {a.x(), a.y(), a.z()});
    return {{"on", on}, {"points", flat}, {"approach", approach}};
  }
};

/// Viewpoint Feature Histogram of the hypothesis's points with normals (PCL's VFH, Rusu et al.):
/// 308 bins (f1, f2, f3, distance and viewpoint components), normalised to sum to 1 so that
/// hypotheses of different point counts compare.
struct VfhDescriptor final : AnnotationOf<VfhDescriptor> {
  static constexpr std::string_view kTypeName = "VfhDescriptor";
  std::vector<double> histogram;
  FieldList Fields() const override { return {{"histogram", histogram}}; }
};

/// Image keypoints inside the hypothesis's region with their binary descriptors (ORB: 32 bytes
/// each), full-resolution pixel coordinates.
struct Keypoints final : AnnotationOf<Keypoints> {
  static constexpr std::string_view kTypeName = "Keypoints";
  std::vector<Eigen::Vector2f> points_px;
  std::vector<float> sizes_px;
  std::vector<float> angles_deg;
  int descriptor_bytes = 0;
  std::vector<uint8_t> descriptors;  // points_px.size() rows of descriptor_bytes bytes
  FieldList Fields() const override {
    std::vector<double> flat;
    for (const auto& p : points_px) flat.insert(flat.end(), {p.x(), p.y()});
    return {{"count", static_cast<double>(points_px.size())},
            {"points", flat},
            {"descriptor_bytes", static_cast<double>(descriptor_bytes)}};
  }
};

/// The 3D cluster a hypothesis came from: point count, centroid and the support it stands on.
struct Cluster final : AnnotationOf<Cluster> {
  static constexpr std::string_view kTypeName = "Cluster";
  Eigen::Vector3d centroid_C = Eigen::Vector3d::Zero();
  int support_index = -1;  // index into the "planes" view, -1 if none
  FieldList Fields() const override {
    return {{"centroid", std::vector<double>{centroid_C.x(), centroid_C.y(), centroid_C.z()}},
            {"support", static_cast<double>(support_index)}};
  }
};

/// Scene annotation: sharpness of the frame as the variance of the Laplacian of its grey image
/// (8-bit grey levels squared). Low values mean a blurred frame; the threshold is the consumer's.
struct BlurScore final : AnnotationOf<BlurScore> {
  static constexpr std::string_view kTypeName = "BlurScore";
  double laplacian_variance = 0.0;
  FieldList Fields() const override { return {{"laplacian_variance", laplacian_variance}}; }
};

/// Scene annotation: how far the camera moved since the previous frame the annotator saw. From the
/// camera poses when both are known (from_pose = 1), else from the image shift alone.
struct CameraMotion final : AnnotationOf<CameraMotion> {
  static constexpr std::string_view kTypeName = "CameraMotion";
  bool from_pose = false;
  double translation_m = 0.0;   // |t| of X_C0C1, 0 without poses
  double rotation_rad = 0.0;    // angle of R_C0C1, 0 without poses
  double image_shift_px = 0.0;  // global image translation between the frames, full resolution
  double elapsed_s = 0.0;       // stamp difference, 0 for the first frame
  FieldList Fields() const override {
    return {{"from_pose", from_pose ? 1.0 : 0.0},
            {"translation", translation_m},
            {"rotation", rotation_rad},
            {"image_shift", image_shift_px},
            {"elapsed", elapsed_s}};
  }
};

/// Name of the view that holds the supporting surfaces of the frame (a SupportPlanes).
inline constexpr char kPlanesView[] = "planes";

/// One horizontal supporting surface (table, counter, shelf floor), camera frame.
/// Plane: normal_C.dot(p_C) + offset_m = 0, with normal_C pointing up (away from the support), so
/// the height of a point above the support is normal_C.dot(p_C) + offset_m.
struct SupportPlane {
  Eigen::Vector3f normal_C = Eigen::Vector3f::UnitZ();
  float offset_m = 0.f;
  Eigen::Vector3f centroid_C = Eigen::Vector3f::Zero();
  /// Orthonormal in-plane axes; (u, v, normal) is right-handed.
  Eigen::Vector3f axis_u_C = Eigen::Vector3f::UnitX();
  Eigen::Vector3f axis_v_C = Eigen::Vector3f::UnitY();
  /// Convex hull of the inliers in plane coordinates (metres along axis_u_C, axis_v_C from
  /// centroid_C), counter-clockwise.
  std::vector<Eigen::Vector2f> hull_uv_m;
  std::vector<int32_t> inlier_pixels;  // ascending indices into the organized frame
  Roi roi;                             // bounding rectangle of the inliers

  float HeightOf(const Eigen::Vector3f& p_C) const { return normal_C.dot(p_C) + offset_m; }
  Eigen::Vector2f PlaneCoordinates(const Eigen::Vector3f& p_C) const {
    const Eigen::Vector3f d = p_C - centroid_C;
    return {axis_u_C.dot(d), axis_v_C.dot(d)};
  }
};

/// The "planes" view: every support found in the frame, largest first, and the up direction used.
struct SupportPlanes {
  std::vector<SupportPlane> planes;
  Eigen::Vector3f up_C = -Eigen::Vector3f::UnitY();  // world up in the camera frame
  bool up_from_pose = false;  // true when up came from Frame::X_WC, false when estimated
};

}  // namespace sherlock
